#include "kernel/journal_check.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "kernel/simulator.h"

namespace leme {

namespace {

// What can be known of a journal entry before the run: its field, entry point, value, task and
// link ends exist and fit, and no set lands on a field a force before it holds. What depends on
// the state at its time (a link into an input that an earlier entry unlinks) is checked then.
Result checkEntry(const Simulator& sim, const JournalEntry& e, std::set<std::string>& forced) {
    const SteeringCommand& c = e.command;
    switch (c.action) {
        case SteeringAction::Link:
        case SteeringAction::Unlink: {
            for (const std::string& path : {c.source, c.target}) {
                if (path.empty()) continue;
                const auto address = parseFieldAddress(path);
                if (!address || !sim.findField(address->path)) {
                    return Result::failure("unknown field " + path +
                                           " (leme-cli fields SCENARIO lists them)");
                }
            }
            return Result::success();
        }
        case SteeringAction::Reschedule:
            for (const auto& task : sim.scheduler().tasks()) {
                if (task->name == c.target) return Result::success();
            }
            if (sim.findModel(c.target)) return Result::success();
            return Result::failure("unknown task " + c.target);
        case SteeringAction::Assign:  // the task and the thread number: nothing depends on time
            return sim.check(c);
        default:
            break;
    }
    if (Result r = sim.check(c); !r) return r;
    const auto address = parseFieldAddress(c.target);
    if (!address || c.target[0] == '@') return Result::success();
    // Forcing is per element: "Path" for a scalar, "Path[i]" for each element of the others.
    const Field* field = sim.findField(address->path);
    std::vector<std::string> keys;
    if (field && field->count() == 1) {
        keys.push_back(address->path);
    } else if (field) {
        for (std::size_t i = 0; i < field->count(); ++i) {
            if (!address->element || *address->element == i) {
                keys.push_back(address->path + "[" + std::to_string(i) + "]");
            }
        }
    }
    if (c.action == SteeringAction::Force) forced.insert(keys.begin(), keys.end());
    if (c.action == SteeringAction::Unforce) {
        for (const std::string& key : keys) forced.erase(key);
    }
    if (c.action == SteeringAction::Set) {
        for (const std::string& key : keys) {
            if (forced.count(key)) {
                return Result::failure(c.target +
                                       " is forced at this time; force the new value, "
                                       "or unforce it first");
            }
        }
    }
    return Result::success();
}

}  // namespace

std::vector<std::string> checkJournal(const Simulator& sim, std::string_view text,
                                      const std::string& path, std::optional<Nanoseconds> after,
                                      std::vector<JournalEntry>& entries) {
    entries.clear();
    std::vector<std::string> syntax;
    parseJournal(text, path, entries, syntax);
    // Every error of the file, in line order: the lines it cannot read, then what it cannot do.
    std::map<int, std::vector<std::string>> byLine;
    for (const std::string& error : syntax) {
        byLine[std::atoi(error.c_str() + path.size() + 1)].push_back(error);
    }
    // The whole journal is checked before the run, and every error is reported. What is forced
    // already (the scenario, --force) counts for the sets that follow.
    std::set<std::string> forced;
    for (const Field* f : sim.fields()) {
        for (std::size_t i = 0; i < f->count(); ++i) {
            if (!f->isForced(i)) continue;
            forced.insert(f->count() > 1 ? f->path() + "[" + std::to_string(i) + "]" : f->path());
        }
    }
    for (const auto& e : entries) {
        Result r = checkEntry(sim, e, forced);
        if (r && after && e.time <= *after) {
            r = Result::failure("entry at " + formatSeconds(e.time) +
                                " s is not after the start time " + formatSeconds(*after) + " s");
        }
        if (!r) {
            // The column points at the word at fault: the path, or the value it cannot take.
            const bool aboutPath = r.message.rfind("unknown ", 0) == 0 ||
                                   r.message.rfind("bad field path", 0) == 0 ||
                                   r.message.find("is forced") != std::string::npos ||
                                   r.message.find("does not exist") != std::string::npos;
            const int column = !aboutPath && e.valueColumn ? e.valueColumn : e.targetColumn;
            byLine[e.line].push_back(path + ":" + std::to_string(e.line) + ":" +
                                     std::to_string(std::max(column, 1)) + ": error: " + r.message);
        }
    }
    std::vector<std::string> errors;
    for (auto& [line, messages] : byLine) {
        errors.insert(errors.end(), messages.begin(), messages.end());
    }
    if (!errors.empty()) entries.clear();
    return errors;
}

std::vector<std::string> checkJournalFile(const Simulator& sim, const std::string& path,
                                          std::optional<Nanoseconds> after,
                                          std::vector<JournalEntry>& entries) {
    std::ifstream in(path);
    if (!in) {
        entries.clear();
        return {path + ": cannot open"};
    }
    std::stringstream text;
    text << in.rdbuf();
    return checkJournal(sim, text.str(), path, after, entries);
}

}  // namespace leme
