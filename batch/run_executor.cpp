#include "batch/run_executor.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <limits>
#include <sstream>

#include "hdf5io/field_columns.h"
#include "kernel/journal_check.h"
#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/session.h"
#include "kernel/session_branch.h"
#include "kernel/simulator.h"
#include "kernel/snapshot_file.h"

namespace leme::batch {

namespace {

// FNV-1a, 64 bits: enough to tell one sweep's records from another's.
void hashBytes(std::uint64_t& h, const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
        h ^= p[i];
        h *= 0x100000001B3ull;
    }
}

void hashFile(std::uint64_t& h, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = path + "\n" + text.str();
    hashBytes(h, s.data(), s.size());
}

// Every field the globs name, once each, in glob order; no match is an error at the line.
bool resolve(const Simulator& sim, const SweepKeep& keep, const std::string& what,
             std::vector<const Field*>& out, std::vector<std::string>* errors) {
    for (const std::string& glob : keep.globs) {
        const auto matched = sim.fieldsMatching(glob);
        if (matched.empty() && errors) {
            errors->push_back(formatError(
                keep.where, what + ": no field matches \"" + glob + "\"" + sim.suggestField(glob)));
        }
        for (const Field* f : matched) {
            if (std::find(out.begin(), out.end(), f) != out.end()) continue;
            if (f->elementKind() == ElementKind::Text && errors) {
                errors->push_back(formatError(keep.where, what + ": " + f->path() +
                                                              " is text; a batch keeps "
                                                              "numbers only"));
            }
            out.push_back(f);
        }
    }
    return !errors || errors->empty();
}

Result setParameter(Simulator& sim, const ParameterValue& p) {
    SteeringCommand command;
    std::size_t bad = 0;
    std::string why;
    if (!parseSteeringArguments(SteeringAction::Set, p.path + " " + p.text, command, bad, why)) {
        return Result::failure("vary " + p.path + " = " + p.text + ": " + why);
    }
    if (Result r = sim.execute(command); !r) {
        return Result::failure("vary " + p.path + " = " + p.text + ": " + r.message);
    }
    return Result::success();
}

}  // namespace

RunExecutor::RunExecutor(const Sweep& sweep, const ModelRegistry& registry)
    : sweep_(sweep), registry_(registry) {}

RunExecutor::~RunExecutor() = default;

bool RunExecutor::prepare(std::vector<std::string>& errors) {
    const std::size_t before = errors.size();
    scenario_ = sweep_.scenario;
    std::uint64_t hash = 0xCBF29CE484222325ull;
    hashBytes(hash, sweep_.text.data(), sweep_.text.size());
    Session session;
    if (sweep_.start.kind == SweepStart::Kind::Session) {
        if (!sweep_.scenario.empty()) {
            errors.push_back(formatError(sweep_.scenarioWhere,
                                         "scenario: a sweep that starts from a session runs the "
                                         "session's scenario; leave this line out"));
            return false;
        }
        if (Result r = Session::open(sweep_.start.file, session); !r) {
            errors.push_back(formatError(sweep_.start.where, "start session: " + r.message));
            return false;
        }
        scenario_ = session.scenario();
        epoch_ = session.epoch();
    }
    LoadedScenario loaded = loadScenario(scenario_, registry_, {epoch_, std::nullopt});
    if (!loaded.simulator) {
        for (const auto& e : loaded.errors) errors.push_back(e);
        if (loaded.errors.empty()) {
            errors.push_back(formatError(sweep_.scenarioWhere, "cannot load " + scenario_));
        }
        return false;
    }
    Simulator& sim = *loaded.simulator;
    layout_.scenarioFile = loaded.mainFile;
    layout_.scenarioFiles = loaded.files;
    for (const auto& f : loaded.files) hashFile(hash, f);
    scenarioHash_ = 0xCBF29CE484222325ull;
    for (const auto& f : loaded.files) hashFile(scenarioHash_, f);

    // The start: a snapshot file, or a session's node at a time (branched once, kept in memory).
    if (sweep_.start.kind == SweepStart::Kind::Snapshot) {
        hashFile(hash, sweep_.start.file);
        if (Result r = restoreSnapshotFile(sim, sweep_.start.file); !r) {
            errors.push_back(formatError(sweep_.start.where, "start snapshot: " + r.message));
            return false;
        }
        start_ = encodeSnapshot(sim);
    } else if (sweep_.start.kind == SweepStart::Kind::Session) {
        const SessionNode* node = session.find(sweep_.start.node);
        if (!node) {
            errors.push_back(formatError(
                sweep_.start.where,
                "start session: " + sweep_.start.file + " has no node " + sweep_.start.node));
            return false;
        }
        if (Result r = prepareBranch(session, *node, sweep_.start.at, sim); !r) {
            errors.push_back(formatError(sweep_.start.where, "start session: " + r.message));
            return false;
        }
        start_ = encodeSnapshot(sim);
        hashBytes(hash, start_.data(), start_.size());
    }
    layout_.startTime = sim.simulationTime();
    if (sweep_.until < layout_.startTime) {
        errors.push_back(formatError(sweep_.untilWhere, "until " + formatSeconds(sweep_.until) +
                                                            " s is before the start at " +
                                                            formatSeconds(layout_.startTime) +
                                                            " s"));
    }

    const std::optional<Nanoseconds> after =
        start_.empty() ? std::nullopt : std::optional<Nanoseconds>(layout_.startTime);
    // Every journal checked whole against the scenario, once: all its errors at file:line.
    auto checkJournal = [&](const std::string& file, const SourceLocation& where,
                            std::vector<JournalEntry>& entries) {
        hashFile(hash, file);
        for (auto& e : checkJournalFile(sim, file, after, entries)) {
            errors.push_back(e == file + ": cannot open"
                                 ? formatError(where, "journal: cannot open " + file)
                                 : e);
        }
    };
    for (const SweepParameter& p : sweep_.parameters) {
        if (p.path == kJournalParameter) {
            for (const std::string& file : p.values) checkJournal(file, p.where, journals_[file]);
            layout_.parameterColumns.push_back(
                {p.path, true, "", "the steering journal the run replays"});
            continue;
        }
        const auto address = parseFieldAddress(p.path);
        const Field* f = address ? sim.findField(address->path) : nullptr;
        if (!f) {
            errors.push_back(formatError(
                p.where,
                "vary: no field " + p.path + sim.suggestField(address ? address->path : p.path)));
            continue;
        }
        const bool random = p.kind != SweepParameter::Kind::List;
        const bool scalar = address->element || f->count() == 1;
        const ElementKind kind = f->elementKind();
        const bool number = f->type() != FieldType::Enum &&
                            (kind == ElementKind::Double || kind == ElementKind::Int32 ||
                             kind == ElementKind::Int64);
        if (random && (!scalar || !number)) {
            errors.push_back(formatError(p.where, "vary " + p.path +
                                                      ": a random value needs a number (one "
                                                      "element of a vector: PATH[i])"));
            continue;
        }
        if (random && kind != ElementKind::Double && p.kind != SweepParameter::Kind::Integer) {
            errors.push_back(formatError(
                p.where,
                "vary " + p.path + ": a whole-number field; draw it with `integer LOW HIGH`"));
            continue;
        }
        // Else every run would fail on the kernel's range check, after the batch started.
        if (p.kind == SweepParameter::Kind::Integer && kind == ElementKind::Int32 &&
            (p.a < std::numeric_limits<std::int32_t>::min() ||
             p.b > std::numeric_limits<std::int32_t>::max())) {
            errors.push_back(formatError(p.where, "vary " + p.path +
                                                      ": a 32-bit field; LOW and HIGH must be "
                                                      "within -2147483648 .. 2147483647"));
            continue;
        }
        layout_.parameterColumns.push_back({p.path, false, f->meta().unit, f->meta().description});
    }
    std::vector<const Field*> finals;
    resolve(sim, sweep_.final, "keep final", finals, &errors);
    layout_.finalColumns = h5::fieldColumns(finals);
    // A kept final value of a varied field gets a name of its own, "final:PATH", in the table
    // and on --run K's lines alike: the run may have moved it from the value it was set to.
    for (h5::Column& c : layout_.finalColumns) {
        for (const h5::Column& parameter : layout_.parameterColumns) {
            if (parameter.name == c.name) c.name = "final:" + c.name;
        }
    }
    if (sweep_.series) {
        std::vector<const Field*> series;
        resolve(sim, *sweep_.series, "keep series", series, &errors);
        layout_.seriesColumns = {{"time", false, "s", "simulation time"}};
        for (auto& c : h5::fieldColumns(series)) layout_.seriesColumns.push_back(std::move(c));
    }
    if (sweep_.journal) checkJournal(*sweep_.journal, sweep_.journalWhere, journal_);
    layout_.hash = hash;
    return errors.size() == before;
}

std::unique_ptr<Simulator> RunExecutor::startedSimulator(std::string& error) const {
    LoadedScenario loaded = loadScenario(scenario_, registry_, {epoch_, std::nullopt});
    if (!loaded.simulator) {
        error = loaded.errors.empty() ? "cannot load " + scenario_ : loaded.errors.front();
        return nullptr;
    }
    // Every run loads the scenario from disk again: one edited during the batch would give the
    // later runs other values under the hash of the first. Such runs fail, saying why (and the
    // next start refuses the folder, as the hash has changed).
    std::uint64_t now = 0xCBF29CE484222325ull;
    for (const auto& f : loaded.files) hashFile(now, f);
    if (now != scenarioHash_) {
        error = "the scenario's files (" + loaded.mainFile +
                " and its includes) changed since "
                "the batch started";
        return nullptr;
    }
    if (!start_.empty()) {
        if (Result r = restoreSnapshot(*loaded.simulator, start_, "the sweep's start"); !r) {
            error = r.message;
            return nullptr;
        }
    }
    return std::move(loaded.simulator);
}

RunRecord RunExecutor::run(std::size_t index) const {
    const auto wallStart = std::chrono::steady_clock::now();
    RunRecord record;
    record.index = index;
    record.parameters = runParameters(sweep_, index);
    auto failed = [&](std::string why) {
        record.ok = false;
        record.error = std::move(why);
        record.finals.clear();
        record.series.clear();
        record.wallSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        return record;
    };
    try {
        std::string error;
        auto sim = startedSimulator(error);
        if (!sim) return failed(error);
        sim->timeKeeper().setSpeed(Speed{});  // as fast as possible, as leme-cli run
        for (const ParameterValue& p : record.parameters) {
            if (p.path == kJournalParameter) {
                sim->scheduleJournal(journals_.at(p.text), p.text);
            } else if (Result r = setParameter(*sim, p); !r) {
                return failed(r.message);
            }
        }
        if (!journal_.empty()) sim->scheduleJournal(journal_, *sweep_.journal);
        std::vector<const Field*> finals;
        resolve(*sim, sweep_.final, "keep final", finals, nullptr);
        std::vector<const Field*> series;
        if (sweep_.series) resolve(*sim, *sweep_.series, "keep series", series, nullptr);
        Nanoseconds nextDue = 0;
        bool first = true;
        std::vector<std::string> texts;  // stays empty: text fields are refused in prepare
        if (!series.empty()) {
            // Every `every` seconds from the first instant, as CsvRecorder's --every.
            sim->addInstantObserver([&](Nanoseconds t) {
                if (!first && t < nextDue) return;
                first = false;
                nextDue = (t / sweep_.seriesEvery + 1) * sweep_.seriesEvery;
                std::vector<double> row{h5::secondsValue(t)};
                for (const Field* f : series) h5::appendFieldValues(*f, row, texts);
                record.series.push_back(std::move(row));
            });
        }
        if (Result r = sim->run(sweep_.until); !r) return failed(r.message);
        if (sim->lastBreak()) {
            return failed("held by breakpoint " + sim->lastBreak()->rule +
                          " at t=" + formatSeconds(sim->lastBreakTime()) + " s");
        }
        for (const Field* f : finals) h5::appendFieldValues(*f, record.finals, texts);
        record.ok = true;
    } catch (const std::exception& e) {
        return failed(std::string("exception: ") + e.what());
    } catch (...) {
        // A model that throws something else must not take the rank down with the batch.
        return failed("exception of an unknown type");
    }
    record.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    return record;
}

}  // namespace leme::batch
