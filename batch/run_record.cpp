#include "batch/run_record.h"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "kernel/literal.h"

namespace leme::batch {

namespace {

std::string hex(std::uint64_t v) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

void appendNumbers(std::string& out, const char* key, const std::vector<double>& values) {
    out += key;
    for (double v : values) out += " " + formatDouble(v);
    out += '\n';
}

bool readNumbers(std::istringstream& in, std::vector<double>& values) {
    for (std::string word; in >> word;) {
        double v = 0;
        const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
        if (ec != std::errc() || end != word.data() + word.size()) return false;
        values.push_back(v);
    }
    return true;
}

}  // namespace

std::string encodeRunRecord(const RunRecord& r, std::uint64_t sweepHash) {
    std::string error = r.error;
    for (char& c : error) {
        if (c == '\n' || c == '\r') c = ' ';
    }
    std::string out = "leme-batch-run 1\nsweep " + hex(sweepHash) + "\nindex " +
                      std::to_string(r.index) + "\nstatus " + (r.ok ? "ok" : "failed") + "\n";
    if (!r.ok) out += "error " + error + "\n";
    out += "wall " + formatDouble(r.wallSeconds) + "\n";
    for (const ParameterValue& p : r.parameters) out += "parameter " + p.path + " " + p.text + "\n";
    if (r.ok) appendNumbers(out, "final", r.finals);
    for (const auto& row : r.series) appendNumbers(out, "row", row);
    return out + "end\n";
}

bool decodeRunRecord(const std::string& text, std::uint64_t sweepHash, RunRecord& r,
                     std::string& error) {
    r = RunRecord{};
    std::istringstream lines(text);
    std::string line;
    if (!std::getline(lines, line) || line != "leme-batch-run 1") {
        error = "not a leme-batch run record";
        return false;
    }
    bool ended = false;
    bool sawStatus = false;
    while (std::getline(lines, line)) {
        const auto space = line.find(' ');
        const std::string key = line.substr(0, space);
        const std::string rest = space == std::string::npos ? "" : line.substr(space + 1);
        std::istringstream words(rest);
        bool good = true;
        if (key == "sweep") {
            if (rest != hex(sweepHash)) {
                error = "a run of another sweep or scenario (hash " + rest + ", this one " +
                        hex(sweepHash) + ")";
                return false;
            }
        } else if (key == "index") {
            good = static_cast<bool>(words >> r.index);
        } else if (key == "status") {
            r.ok = rest == "ok";
            good = r.ok || rest == "failed";
            sawStatus = true;
        } else if (key == "error") {
            r.error = rest;
        } else if (key == "wall") {
            std::vector<double> w;
            good = readNumbers(words, w) && w.size() == 1;
            if (good) r.wallSeconds = w[0];
        } else if (key == "parameter") {
            const auto gap = rest.find(' ');
            good = gap != std::string::npos;
            if (good) r.parameters.push_back({rest.substr(0, gap), rest.substr(gap + 1)});
        } else if (key == "final") {
            good = readNumbers(words, r.finals);
        } else if (key == "row") {
            r.series.emplace_back();
            good = readNumbers(words, r.series.back());
        } else if (key == "end") {
            ended = true;
            break;
        } else {
            good = false;
        }
        if (!good) {
            error = "a damaged line: " + line;
            return false;
        }
    }
    if (!ended || !sawStatus) {
        error = "an incomplete record";
        return false;
    }
    return true;
}

}  // namespace leme::batch
