#include "app/cli_options.h"

namespace leme::cli {

std::string usage() {
    return "usage:\n"
           "  leme-cli validate SCENARIO\n"
           "  leme-cli fields   SCENARIO\n"
           "  leme-cli run      SCENARIO [--until SECONDS] "
           "[--mode afap|realtime|accelerated:FACTOR]\n"
           "                    [--epoch 2014-03-20T12:00:00Z] [--set PATH=VALUE]... "
           "[--force PATH=VALUE]...\n"
           "                    [--journal FILE] [--record FILE.csv --fields GLOB[,GLOB...] "
           "[--every SECONDS]]\n"
           "                    [--print-final GLOB[,GLOB...]] [--write-journal FILE]\n"
           "SCENARIO is a scenario folder (its scenario.leme) or a .leme file.\n";
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::string item =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (!item.empty()) items.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return items;
}

bool parseOptions(const std::vector<std::string>& args, Options& o, std::string& error) {
    if (args.empty()) {
        error = "missing command";
        return false;
    }
    o.command = args[0];
    if (o.command == "help" || o.command == "--help" || o.command == "-h") {
        o.command = "help";
        return true;
    }
    if (o.command != "validate" && o.command != "fields" && o.command != "run") {
        error = "unknown command \"" + o.command + "\" (expected validate, fields or run)";
        return false;
    }
    if (args.size() < 2 || args[1].rfind("--", 0) == 0) {
        error = o.command + ": missing SCENARIO";
        return false;
    }
    o.scenario = args[1];
    bool haveFields = false;
    bool haveEvery = false;
    for (std::size_t i = 2; i < args.size(); ++i) {
        const std::string& flag = args[i];
        if (o.command != "run") {
            error = o.command + " takes no option " + flag;
            return false;
        }
        if (i + 1 >= args.size()) {
            error = flag + " needs a value";
            return false;
        }
        const std::string& value = args[++i];
        auto assignment = [&](std::vector<Assignment>& list) {
            const auto eq = value.find('=');
            if (eq == std::string::npos || eq == 0) {
                error = flag + " " + value + ": expected PATH=VALUE";
                return false;
            }
            list.push_back({value.substr(0, eq), value.substr(eq + 1), value});
            return true;
        };
        if (flag == "--until") {
            o.until = parseSeconds(value);
            if (!o.until || *o.until < 0) {
                error = "--until " + value + ": expected a non-negative time in seconds";
                return false;
            }
        } else if (flag == "--mode") {
            if (!parseSpeed(value, o.speed, error)) {
                error = "--mode: " + error;
                return false;
            }
        } else if (flag == "--epoch") {
            o.epoch = parseUtc(value);
            if (!o.epoch) {
                error = "--epoch " + value + ": expected a UTC time like 2014-03-20T12:00:00Z";
                return false;
            }
        } else if (flag == "--set") {
            if (!assignment(o.sets)) return false;
        } else if (flag == "--force") {
            if (!assignment(o.forces)) return false;
        } else if (flag == "--journal") {
            o.journal = value;
        } else if (flag == "--write-journal") {
            o.writeJournal = value;
        } else if (flag == "--record") {
            o.record = value;
        } else if (flag == "--fields") {
            o.recordFields = splitList(value);
            haveFields = true;
        } else if (flag == "--every") {
            auto every = parseSeconds(value);
            if (!every || *every <= 0) {
                error = "--every " + value + ": expected a positive time in seconds";
                return false;
            }
            o.every = *every;
            haveEvery = true;
        } else if (flag == "--print-final") {
            o.printFinal = splitList(value);
        } else {
            error = "unknown option " + flag;
            return false;
        }
    }
    if (o.record && (!haveFields || o.recordFields.empty())) {
        error = "--record needs --fields GLOB[,GLOB...]";
        return false;
    }
    if (!o.record && (haveFields || haveEvery)) {
        error = "--fields and --every go with --record FILE.csv";
        return false;
    }
    return true;
}

}  // namespace leme::cli
