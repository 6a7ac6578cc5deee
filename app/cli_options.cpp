#include "app/cli_options.h"

#include <algorithm>
#include <charconv>

#include "kernel/journal.h"
#include "kernel/scheduler.h"

namespace leme::cli {

std::string usage() {
    return "usage:\n"
           "  leme-cli validate SCENARIO\n"
           "  leme-cli fields   SCENARIO\n"
           "  leme-cli deps     [SCENARIO] PATH    # the fields PATH affects, one a line\n"
           "  leme-cli describe [SCENARIO] PATH    # type, unit, kind, range, links of a field\n"
           "  leme-cli run      SCENARIO [--until SECONDS] "
           "[--mode afap|realtime|accelerated:FACTOR]\n"
           "                    [--epoch 2014-03-20T12:00:00Z] [--set PATH=VALUE]... "
           "[--force PATH=VALUE]...\n"
           "                    [--unforce PATH]... [--trigger ENTRYPOINT]... "
           "[--link 'FROM -> TO']...\n"
           "                    [--unlink TO]... [--reschedule 'TASK PERIOD [OFFSET]']...\n"
           "                    [--threads N] [--assign 'TASK THREAD']...\n"
           "                    [--journal FILE] [--record FILE.csv|FILE.h5 "
           "--fields GLOB[,GLOB...] [--every SECONDS]]\n"
           "                    [--print-final GLOB[,GLOB...]] [--write-journal FILE]\n"
           "                    [--snapshot-at T=FILE]... [--restore FILE] "
           "[--break 'PATH OP VALUE']...\n"
           "                    [--snapshot-at break=FILE]   (a breakpoint hit exits 3)\n"
           "                    [--session DIR [--session-fields GLOB[,GLOB...]]] "
           "[--title TEXT] [--note TEXT]\n"
           "                    [--snapshot-every S=DIR]\n"
           "  leme-cli tree     SESSION\n"
           "  leme-cli branch   SESSION --from NODE --at T [--journal FILE] [--until T2] "
           "[--title TEXT]\n"
           "                    [--note TEXT] [--print-final GLOB[,GLOB...]]\n"
           "  leme-cli export   SESSION --node NODE --fields GLOB[,GLOB...] "
           "--csv FILE | --h5 FILE\n"
           "  leme-cli models                     # the model reference (docs/models.md)\n"
           "  leme-cli serve    SCENARIO [--listen ADDR:PORT] [--token-file FILE] [--read-only]\n"
           "                    [--cert FILE --key FILE] ...  # remote steering (docs/remote.md)\n"
           "SCENARIO is a scenario folder (its scenario.leme) or a .leme file; SESSION a folder\n"
           "made by run --session. Steering options apply at time 0, in the order given.\n"
           "A session records every state field; --session-fields adds others (outputs such as\n"
           "modes, flags, sensor readings) so export can write them; branches record the same.\n";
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
    if (o.command == "models") {
        if (args.size() > 1) {
            error = "models takes no arguments";
            return false;
        }
        return true;
    }
    const bool onSession = o.command == "tree" || o.command == "branch" || o.command == "export";
    const bool onField = o.command == "deps" || o.command == "describe";
    if (o.command != "validate" && o.command != "fields" && o.command != "run" && !onSession &&
        !onField) {
        error = "unknown command \"" + o.command +
                "\" (expected validate, fields, deps, describe, run, tree, branch, export or "
                "models)";
        return false;
    }
    if (onField && args.size() == 2 && args[1].rfind("--", 0) != 0) {
        // "describe PATH": a field of the baseline, the scenario Leme opens by default.
        o.scenario = LEME_DEFAULT_SCENARIO;
        o.fieldPath = args[1];
        return true;
    }
    if (args.size() < 2 || args[1].rfind("--", 0) == 0) {
        error = o.command + (onSession ? ": missing SESSION" : ": missing SCENARIO");
        return false;
    }
    o.scenario = args[1];
    if (onField) {
        if (args.size() != 3 || args[2].rfind("--", 0) == 0) {
            error = o.command +
                    " takes [SCENARIO] PATH (a field path, as leme-cli fields lists; the "
                    "baseline without SCENARIO)";
            return false;
        }
        o.fieldPath = args[2];
        return true;
    }
    bool haveFields = false;
    bool haveEvery = false;
    for (std::size_t i = 2; i < args.size(); ++i) {
        const std::string& flag = args[i];
        // Which command takes which option.
        static const std::vector<std::string> runOnly = {
            "--mode",           "--epoch",         "--set",
            "--force",          "--write-journal", "--record",
            "--fields",         "--every",         "--snapshot-at",
            "--restore",        "--break",         "--session",
            "--snapshot-every", "--unforce",       "--trigger",
            "--link",           "--unlink",        "--reschedule",
            "--session-fields", "--threads",       "--assign"};
        const bool forRun = o.command == "run";
        const bool forBranch =
            o.command == "branch" &&
            (flag == "--from" || flag == "--at" || flag == "--journal" || flag == "--until" ||
             flag == "--title" || flag == "--note" || flag == "--print-final");
        const bool forExport = o.command == "export" && (flag == "--node" || flag == "--fields" ||
                                                         flag == "--csv" || flag == "--h5");
        const bool runFlag = std::find(runOnly.begin(), runOnly.end(), flag) != runOnly.end() ||
                             flag == "--until" || flag == "--journal" || flag == "--print-final" ||
                             flag == "--title" || flag == "--note";
        if (!(forRun && runFlag) && !forBranch && !forExport) {
            error = o.command + " takes no option " + flag;
            if (flag == "--session-fields") {
                error +=
                    " (a session chooses its fields when run --session makes it; every "
                    "branch records the fields its parent records)";
            }
            return false;
        }
        if (i + 1 >= args.size()) {
            error = flag + " needs a value";
            return false;
        }
        const std::string& value = args[++i];
        // A steering option reads as the journal command of the same name; --set and --force
        // take PATH=VALUE.
        auto steering = [&](SteeringAction action) {
            std::string words = value;
            if (action == SteeringAction::Set || action == SteeringAction::Force) {
                const auto eq = value.find('=');
                if (eq == std::string::npos || eq == 0) {
                    error = flag + " " + value + ": expected PATH=VALUE";
                    return false;
                }
                words = value.substr(0, eq) + " " + value.substr(eq + 1);
            }
            SteeringOption option{flag, value, {}};
            std::size_t bad = 0;
            std::string why;
            if (!parseSteeringArguments(action, words, option.command, bad, why)) {
                error = flag + " " + value + ": " + why;
                return false;
            }
            o.steering.push_back(std::move(option));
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
            if (!steering(SteeringAction::Set)) return false;
        } else if (flag == "--force") {
            if (!steering(SteeringAction::Force)) return false;
        } else if (flag == "--unforce") {
            if (!steering(SteeringAction::Unforce)) return false;
        } else if (flag == "--trigger") {
            if (!steering(SteeringAction::Trigger)) return false;
        } else if (flag == "--link") {
            if (!steering(SteeringAction::Link)) return false;
        } else if (flag == "--unlink") {
            if (!steering(SteeringAction::Unlink)) return false;
        } else if (flag == "--reschedule") {
            if (!steering(SteeringAction::Reschedule)) return false;
        } else if (flag == "--assign") {
            if (!steering(SteeringAction::Assign)) return false;
        } else if (flag == "--threads") {
            std::size_t n = 0;
            auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
            if (ec != std::errc() || end != value.data() + value.size() || n < 1 ||
                n > Scheduler::kMaxThreads) {
                error = "--threads " + value + ": expected a count from 1 to " +
                        std::to_string(Scheduler::kMaxThreads);
                return false;
            }
            o.threads = n;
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
        } else if (flag == "--snapshot-at" && value.rfind("break=", 0) == 0 && value.size() > 6) {
            o.snapshotAtBreak = value.substr(6);
        } else if (flag == "--snapshot-at") {
            const auto eq = value.find('=');
            auto time = eq == std::string::npos ? std::nullopt : parseSeconds(value.substr(0, eq));
            if (!time || *time < 0 || eq + 1 >= value.size()) {
                error = "--snapshot-at " + value + ": expected SECONDS=FILE or break=FILE";
                return false;
            }
            o.snapshotsAt.push_back({*time, value.substr(eq + 1)});
        } else if (flag == "--restore") {
            o.restore = value;
        } else if (flag == "--break") {
            o.breaks.push_back(value);
        } else if (flag == "--session") {
            o.session = value;
        } else if (flag == "--session-fields") {
            o.sessionFields = splitList(value);
            if (o.sessionFields.empty()) {
                error = "--session-fields " + value + ": expected GLOB[,GLOB...]";
                return false;
            }
        } else if (flag == "--title") {
            o.title = value;
        } else if (flag == "--note") {
            o.note = value;
        } else if (flag == "--snapshot-every") {
            const auto eq = value.find('=');
            auto every = eq == std::string::npos ? std::nullopt : parseSeconds(value.substr(0, eq));
            if (!every || *every <= 0 || eq + 1 >= value.size()) {
                error = "--snapshot-every " + value + ": expected SECONDS=DIR";
                return false;
            }
            o.snapshotEvery = every;
            o.snapshotDirectory = value.substr(eq + 1);
        } else if (flag == "--from" || flag == "--node") {
            o.node = value;
        } else if (flag == "--at") {
            o.at = parseSeconds(value);
            if (!o.at || *o.at < 0) {
                error = "--at " + value + ": expected a non-negative time in seconds";
                return false;
            }
        } else if (flag == "--csv") {
            o.csv = value;
        } else if (flag == "--h5") {
            o.h5 = value;
        } else {
            error = "unknown option " + flag;
            return false;
        }
    }
    if (o.command == "branch" && (o.node.empty() || !o.at)) {
        error = "branch needs --from NODE and --at T";
        return false;
    }
    if (o.command == "export" && (o.node.empty() || o.recordFields.empty() || (!o.csv && !o.h5))) {
        error = "export needs --node NODE, --fields GLOB[,GLOB...] and --csv FILE or --h5 FILE";
        return false;
    }
    if (o.command == "export") return true;
    if (o.record && (!haveFields || o.recordFields.empty())) {
        error = "--record needs --fields GLOB[,GLOB...]";
        return false;
    }
    if (!o.record && (haveFields || haveEvery)) {
        error = "--fields and --every go with --record FILE.csv";
        return false;
    }
    if (!o.sessionFields.empty() && !o.session) {
        error = "--session-fields goes with --session DIR";
        return false;
    }
    return true;
}

}  // namespace leme::cli
