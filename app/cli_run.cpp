// leme-cli validate, fields and run, and the run driver that branch shares.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "app/cli_commands.h"
#include "kernel/csv_recorder.h"
#include "kernel/journal_check.h"
#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/session_recorder.h"
#include "kernel/snapshot_file.h"
#ifdef LEME_WITH_HDF5
#include "hdf5io/h5_recorder.h"
#endif

namespace leme::cli {

namespace {

std::atomic<bool> interrupted{false};

// Every glob must match at least one field: a typo should not silently record nothing.
bool resolveGlobs(const Simulator& sim, const std::vector<std::string>& globs,
                  std::vector<const Field*>& out, std::string& error) {
    for (const auto& glob : globs) {
        auto matched = sim.fieldsMatching(glob);
        if (matched.empty()) {
            const bool pattern = glob.find_first_of("*?[") != std::string::npos;
            error = "no field matches \"" + glob + "\"" +
                    (pattern ? " (leme-cli fields SCENARIO lists them)" : sim.suggestField(glob));
            return false;
        }
        for (Field* f : matched) {
            if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
        }
    }
    return true;
}

// The steering options, at time 0 in the order given, through the same path as any command.
bool applySteering(Simulator& sim, const std::vector<SteeringOption>& options) {
    for (const SteeringOption& o : options) {
        const Result r = sim.execute(o.command);
        if (!r) {
            fail(o.flag + " " + o.original + ": " + r.message);
            return false;
        }
        // The kernel's note on an applied command (a clamp, a set a link will overwrite).
        if (!r.message.empty()) {
            std::cerr << "leme-cli: warning: " << o.flag << " " << o.original << ": " << r.message
                      << '\n';
        }
    }
    return true;
}

}  // namespace

int fail(const std::string& message) {
    std::cerr << "leme-cli: " << message << '\n';
    return kExitError;
}

std::unique_ptr<Simulator> loadForCli(const std::string& scenario,
                                      std::optional<TaiNanoseconds> epoch,
                                      const ModelRegistry& registry) {
    ScenarioOptions scenarioOptions;
    scenarioOptions.epoch = epoch;
    LoadedScenario loaded = loadScenario(scenario, registry, scenarioOptions);
    for (const auto& e : loaded.errors) std::cerr << e << '\n';
    if (loaded.simulator) {
        loaded.simulator->logger().addListener([](const LogEntry& e) {
            if (e.level == LogLevel::Warning || e.level == LogLevel::Error) {
                std::cerr << formatLogEntry(e) << '\n';
            }
        });
    }
    return std::move(loaded.simulator);
}

bool scheduleJournalFile(Simulator& sim, const std::string& path,
                         std::optional<Nanoseconds> after) {
    std::vector<JournalEntry> entries;
    const std::vector<std::string> errors = checkJournalFile(sim, path, after, entries);
    if (errors.size() == 1 && errors.front() == path + ": cannot open") {
        fail("--journal " + errors.front());
        return false;
    }
    for (const std::string& message : errors) std::cerr << message << '\n';
    if (!errors.empty()) {
        std::cerr << path << ": " << errors.size() << (errors.size() == 1 ? " error" : " errors")
                  << "; nothing was run\n";
        return false;
    }
    sim.scheduleJournal(std::move(entries), path);
    return true;
}

int commandValidate(const Options& options, const ModelRegistry& registry) {
    auto sim = loadForCli(options.scenario, options.epoch, registry);
    if (!sim) return kExitError;
    std::cout << scenarioMainFile(options.scenario) << ": ok (" << sim->fields().size()
              << " fields, " << sim->scheduler().tasks().size() << " tasks)\n";
    return 0;
}

int commandFields(const Options& options, const ModelRegistry& registry) {
    auto sim = loadForCli(options.scenario, options.epoch, registry);
    if (!sim) return kExitError;
    for (const Field* f : sim->fields()) {
        const auto& meta = f->meta();
        std::cout << f->path() << '\t' << fieldTypeName(f->type(), f->count()) << '\t'
                  << (meta.unit.empty() ? "-" : meta.unit) << '\t' << fieldKindName(meta.kind)
                  << '\t' << meta.description << '\n';
    }
    return 0;
}

namespace {

// The --break rules, "break1", "break2"..., resolved into `set`; false with the message said.
bool addBreaks(BreakpointSet& set, const Simulator& sim, const std::vector<std::string>& breaks) {
    for (std::size_t i = 0; i < breaks.size(); ++i) {
        BreakRule rule;
        std::string error;
        if (!parseBreakRule(breaks[i], rule, error)) {
            fail("--break: " + error);
            return false;
        }
        if (Result r = set.add({"break" + std::to_string(i + 1), {rule}, false, true}, sim); !r) {
            fail("--break " + breaks[i] + ": " + r.message);
            return false;
        }
    }
    return true;
}

}  // namespace

bool checkRunOptions(const Simulator& sim, const Options& options) {
    std::vector<const Field*> fields;
    std::string error;
    if (options.record && !resolveGlobs(sim, options.recordFields, fields, error)) {
        fail("--fields: " + error);
        return false;
    }
    if (!resolveGlobs(sim, options.printFinal, fields, error)) {
        fail("--print-final: " + error);
        return false;
    }
    BreakpointSet probe;  // resolved against the simulator, then dropped
    return addBreaks(probe, sim, options.breaks);
}

bool isHdf5File(const std::string& path) {
    return path.ends_with(".h5") || path.ends_with(".hdf5");
}

int driveRun(Simulator& sim, const Options& options, SessionRecorder* recorder) {
    std::unique_ptr<CsvRecorder> csv;
#ifdef LEME_WITH_HDF5
    std::unique_ptr<h5::Recorder> hdf5;  // --record FILE.h5: the CSV's columns, in HDF5
#endif
    if (options.record && isHdf5File(*options.record)) {
#ifdef LEME_WITH_HDF5
        std::vector<const Field*> fields;
        std::string error;
        if (!resolveGlobs(sim, options.recordFields, fields, error))
            return fail("--fields: " + error);
        hdf5 = std::make_unique<h5::Recorder>(fields, options.every);
        if (Result r = hdf5->open(*options.record, "leme-cli run", options.scenario); !r)
            return fail("--record " + r.message);
        sim.addInstantObserver([&](Nanoseconds t) { hdf5->record(t); });
#else
        return fail("--record " + *options.record +
                    ": this leme-cli was built without HDF5 (install libhdf5-dev and build "
                    "again), or record a .csv");
#endif
    } else if (options.record) {
        std::vector<const Field*> fields;
        std::string error;
        if (!resolveGlobs(sim, options.recordFields, fields, error))
            return fail("--fields: " + error);
        csv = std::make_unique<CsvRecorder>(fields, options.every);
        if (!csv->open(*options.record))
            return fail("--record " + *options.record + ": cannot write");
        sim.addInstantObserver([&](Nanoseconds t) { csv->record(t); });
    }
    std::vector<const Field*> finalFields;
    if (!options.printFinal.empty()) {
        std::string error;
        if (!resolveGlobs(sim, options.printFinal, finalFields, error)) {
            return fail("--print-final: " + error);
        }
    }
    if (!addBreaks(sim.breakpoints(), sim, options.breaks)) return kExitError;

    // Automatic snapshots every N seconds of simulation time, named by their time.
    Nanoseconds nextSnapshot = 0;
    std::string snapshotError;
    if (options.snapshotEvery) {
        std::error_code ec;
        std::filesystem::create_directories(options.snapshotDirectory, ec);
        if (ec) return fail("--snapshot-every: " + options.snapshotDirectory + ": " + ec.message());
        sim.addInstantObserver([&](Nanoseconds t) {
            if (t < nextSnapshot || !snapshotError.empty()) return;
            const auto path =
                std::filesystem::path(options.snapshotDirectory) / (formatSeconds(t) + ".snap");
            if (Result r = storeSnapshotFile(sim, path.string()); !r) snapshotError = r.message;
            nextSnapshot = (t / *options.snapshotEvery + 1) * *options.snapshotEvery;
        });
    }

    // Ctrl-C ends the run cleanly: outputs are still written.
    std::signal(SIGINT, [](int) { interrupted = true; });
    sim.addInstantObserver([&](Nanoseconds) {
        if (interrupted) sim.post(ControlCommand{RunRequest::Exit, std::nullopt});
    });

    // Run in legs: to each snapshot time, then to the end; a breakpoint ends the run.
    std::vector<SnapshotAt> snapshots = options.snapshotsAt;
    std::stable_sort(snapshots.begin(), snapshots.end(),
                     [](const SnapshotAt& a, const SnapshotAt& b) { return a.time < b.time; });
    const auto wallStart = std::chrono::steady_clock::now();
    Result outcome = Result::success();
    std::optional<BreakpointSet::Hit> hit;
    auto leg = [&](std::optional<Nanoseconds> to) {
        outcome = sim.run(to);
        if (sim.lastBreak()) hit = sim.lastBreak();
        return outcome.ok && !hit && sim.state() == SimulatorState::Standby;
    };
    bool going = true;
    for (const SnapshotAt& s : snapshots) {
        if (options.until && s.time > *options.until) {
            std::cerr << "leme-cli: warning: --snapshot-at " << formatSeconds(s.time) << "="
                      << s.file << ": after --until " << formatSeconds(*options.until)
                      << "; no snapshot taken\n";
            continue;
        }
        if (s.time < sim.simulationTime()) {
            std::cerr << "leme-cli: warning: --snapshot-at " << formatSeconds(s.time) << "="
                      << s.file << ": before the start time " << formatSeconds(sim.simulationTime())
                      << "; no snapshot taken\n";
            continue;
        }
        if (!(going = leg(s.time))) break;
        if (Result r = storeSnapshotFile(sim, s.file); !r)
            return fail("--snapshot-at: " + r.message);
    }
    if (going) leg(options.until);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

    int exitCode = 0;
    if (!snapshotError.empty()) exitCode = fail("--snapshot-every: " + snapshotError);
    if (csv && !csv->finish()) exitCode = fail("--record " + *options.record + ": write failed");
#ifdef LEME_WITH_HDF5
    if (hdf5) {
        if (Result r = hdf5->close(); !r) exitCode = fail("--record " + r.message);
    }
#endif
    if (recorder) {
        if (Result r = recorder->finish(); !r) exitCode = fail("--session: " + r.message);
        if (!options.note.empty()) recorder->setNote(options.note);
    }
    if (hit) {
        std::cout << "break: " << hit->rule << " at t=" << formatSeconds(sim.lastBreakTime())
                  << '\n';
        if (exitCode == 0) exitCode = kExitBreak;
        if (options.snapshotAtBreak) {
            if (Result r = storeSnapshotFile(sim, *options.snapshotAtBreak); !r) {
                exitCode = fail("--snapshot-at break=: " + r.message);
            }
        }
    }
    for (const Field* f : finalFields) std::cout << f->path() << " = " << f->valueText() << '\n';
    if (options.writeJournal) {
        if (Result r = writeJournalFile(*options.writeJournal, sim.journal()); !r) {
            exitCode = fail("--write-journal " + r.message);
        }
    }
    const double simulated = nanosecondsToSeconds(sim.simulationTime());
    std::fprintf(stderr,
                 "leme-cli: %s s simulated, %llu instants, %llu entry points, %.3f s wall "
                 "(%.0fx real time), %llu overruns\n",
                 formatSeconds(sim.simulationTime()).c_str(),
                 static_cast<unsigned long long>(sim.instantsExecuted()),
                 static_cast<unsigned long long>(sim.scheduler().dispatchCount()), wall,
                 wall > 0 ? simulated / wall : 0.0,
                 static_cast<unsigned long long>(sim.overruns()));
    if (!outcome) return fail(outcome.message);
    return exitCode;
}

int commandRun(const Options& options, const ModelRegistry& registry) {
    auto sim = loadForCli(options.scenario, options.epoch, registry);
    if (!sim) return kExitError;
    if (options.threads) sim->scheduler().setThreadCount(*options.threads);
    sim->timeKeeper().setSpeed(options.speed);
    if (options.restore) {
        if (Result r = restoreSnapshotFile(*sim, *options.restore); !r) {
            return fail("--restore: " + r.message);
        }
        if (options.until && *options.until < sim->simulationTime()) {
            return fail("--until " + formatSeconds(*options.until) +
                        " is before the snapshot's time " + formatSeconds(sim->simulationTime()) +
                        " s: nothing would run");
        }
    }
    if (!applySteering(*sim, options.steering)) return kExitError;
    // After a restore, a journal continues from the snapshot's time.
    const std::optional<Nanoseconds> after =
        options.restore ? std::optional<Nanoseconds>(sim->simulationTime()) : std::nullopt;
    if (options.journal && !scheduleJournalFile(*sim, *options.journal, after)) {
        return kExitError;
    }
    Session session;
    std::unique_ptr<SessionRecorder> recorder;
    if (options.session) {
        // The fields are checked before the folder is made: a typo leaves nothing behind.
        std::vector<const Field*> recorded;
        if (Result r = SessionRecorder::fieldsToRecord(*sim, options.sessionFields, recorded); !r) {
            return fail("--session-fields: " + r.message);
        }
        if (Result r =
                Session::create(*options.session, scenarioMainFile(options.scenario), options.epoch,
                                sim->identity(), session, options.sessionFields);
            !r) {
            return fail("--session: " + r.message);
        }
        const std::size_t state = SessionRecorder::recordedFields(*sim).size();
        if (options.sessionFields.empty()) {
            std::cerr << "leme-cli: session " << *options.session << " records the " << state
                      << " state fields; to export outputs too (modes, flags, sensor outputs), "
                         "run with --session-fields GLOB[,GLOB...]\n";
        } else {
            std::cerr << "leme-cli: session " << *options.session << " records " << recorded.size()
                      << " fields: the " << state << " state fields and " << recorded.size() - state
                      << " more from --session-fields\n";
        }
        SessionNode root{"0", "", sim->simulationTime(), sim->simulationTime(),
                         options.title.empty() ? "run" : options.title};
        recorder = std::make_unique<SessionRecorder>(*sim, session, root);
        if (Result r = recorder->start(); !r) return fail("--session: " + r.message);
    }
    return driveRun(*sim, options, recorder.get());
}

}  // namespace leme::cli
