// leme-cli: the headless runner. Validates a scenario, lists its fields, or runs it with
// steering commands, a journal to replay, CSV recording and final values. Exit 0 on success,
// 2 on any error (with a message on stderr).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli_options.h"
#include "kernel/csv_recorder.h"
#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace {

using namespace leme;

constexpr int kExitError = 2;
std::atomic<bool> interrupted{false};

int fail(const std::string& message) {
    std::cerr << "leme-cli: " << message << '\n';
    return kExitError;
}

std::unique_ptr<Simulator> load(const cli::Options& options, const ModelRegistry& registry) {
    ScenarioOptions scenarioOptions;
    scenarioOptions.epoch = options.epoch;
    LoadedScenario loaded = loadScenario(options.scenario, registry, scenarioOptions);
    for (const auto& e : loaded.errors) std::cerr << e << '\n';
    return std::move(loaded.simulator);
}

// Every glob must match at least one field: a typo should not silently record nothing.
bool resolveGlobs(const Simulator& sim, const std::vector<std::string>& globs,
                  std::vector<const Field*>& out, std::string& error) {
    for (const auto& glob : globs) {
        auto matched = sim.fieldsMatching(glob);
        if (matched.empty()) {
            error = "no field matches \"" + glob + "\"";
            return false;
        }
        for (Field* f : matched) {
            if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
        }
    }
    return true;
}

int commandValidate(const cli::Options& options, const ModelRegistry& registry) {
    auto sim = load(options, registry);
    if (!sim) return kExitError;
    std::cout << scenarioMainFile(options.scenario) << ": ok (" << sim->fields().size()
              << " fields, " << sim->scheduler().tasks().size() << " tasks)\n";
    return 0;
}

int commandFields(const cli::Options& options, const ModelRegistry& registry) {
    auto sim = load(options, registry);
    if (!sim) return kExitError;
    for (const Field* f : sim->fields()) {
        const auto& meta = f->meta();
        std::cout << f->path() << '\t' << fieldTypeName(f->type(), f->count()) << '\t'
                  << (meta.unit.empty() ? "-" : meta.unit) << '\t' << fieldKindName(meta.kind)
                  << '\t' << meta.description << '\n';
    }
    return 0;
}

int commandRun(const cli::Options& options, const ModelRegistry& registry) {
    auto sim = load(options, registry);
    if (!sim) return kExitError;
    sim->logger().addListener([](const LogEntry& e) {
        if (e.level == LogLevel::Warning || e.level == LogLevel::Error) {
            std::cerr << formatLogEntry(e) << '\n';
        }
    });
    sim->timeKeeper().setSpeed(options.speed);

    // Steering at time 0, after initialisation, through the same path as any command.
    auto steer = [&](const std::vector<cli::Assignment>& list, SteeringAction action,
                     const char* flag) {
        for (const auto& a : list) {
            LiteralError literalError;
            auto literal = parseLiteral(a.value, &literalError);
            if (!literal) {
                fail(std::string(flag) + " " + a.original + ": " + literalError.message);
                return false;
            }
            if (Result r = sim->execute({action, a.path, *literal}); !r) {
                fail(std::string(flag) + " " + a.original + ": " + r.message);
                return false;
            }
        }
        return true;
    };
    if (!steer(options.sets, SteeringAction::Set, "--set") ||
        !steer(options.forces, SteeringAction::Force, "--force")) {
        return kExitError;
    }

    if (options.journal) {
        std::ifstream in(*options.journal);
        if (!in) return fail("--journal " + *options.journal + ": cannot open");
        std::stringstream text;
        text << in.rdbuf();
        std::vector<JournalEntry> entries;
        std::string error;
        if (!parseJournal(text.str(), *options.journal, entries, error)) {
            std::cerr << error << '\n';
            return kExitError;
        }
        for (const auto& e : entries) {
            if (Result r = sim->check(e.command); !r) {
                std::cerr << *options.journal << ":" << e.line << ":1: error: " << r.message
                          << '\n';
                return kExitError;
            }
        }
        sim->scheduleJournal(std::move(entries));
    }

    std::unique_ptr<CsvRecorder> recorder;
    if (options.record) {
        std::vector<const Field*> fields;
        std::string error;
        if (!resolveGlobs(*sim, options.recordFields, fields, error)) {
            return fail("--fields: " + error);
        }
        recorder = std::make_unique<CsvRecorder>(fields, options.every);
        if (!recorder->open(*options.record)) return fail("--record " + *options.record +
                                                          ": cannot write");
        sim->addInstantObserver([&](Nanoseconds t) { recorder->record(t); });
    }
    std::vector<const Field*> finalFields;
    if (!options.printFinal.empty()) {
        std::string error;
        if (!resolveGlobs(*sim, options.printFinal, finalFields, error)) {
            return fail("--print-final: " + error);
        }
    }

    // Ctrl-C ends the run cleanly: outputs are still written.
    std::signal(SIGINT, [](int) { interrupted = true; });
    sim->addInstantObserver([&](Nanoseconds) {
        if (interrupted) sim->post(ControlCommand{RunRequest::Exit, std::nullopt});
    });

    const auto wallStart = std::chrono::steady_clock::now();
    const Result outcome = sim->run(options.until);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    if (recorder && !recorder->good()) return fail("--record " + *options.record + ": write failed");

    for (const Field* f : finalFields) std::cout << f->path() << " = " << f->valueText() << '\n';
    if (options.writeJournal) {
        std::ofstream out(*options.writeJournal, std::ios::trunc);
        out << formatJournal(sim->journal());
        if (!out) return fail("--write-journal " + *options.writeJournal + ": cannot write");
    }

    const double simulated = nanosecondsToSeconds(sim->simulationTime());
    std::fprintf(stderr,
                 "leme-cli: %s s simulated, %llu instants, %llu entry points, %.3f s wall "
                 "(%.0fx real time), %llu overruns\n",
                 formatSeconds(sim->simulationTime()).c_str(),
                 static_cast<unsigned long long>(sim->instantsExecuted()),
                 static_cast<unsigned long long>(sim->scheduler().dispatchCount()), wall,
                 wall > 0 ? simulated / wall : 0.0,
                 static_cast<unsigned long long>(sim->overruns()));
    if (!outcome) return fail(outcome.message);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    cli::Options options;
    std::string error;
    if (!cli::parseOptions(args, options, error)) {
        std::cerr << "leme-cli: " << error << "\n" << cli::usage();
        return kExitError;
    }
    if (options.command == "help") {
        std::cout << cli::usage();
        return 0;
    }
    ModelRegistry registry;
    models::registerAllModels(registry);
    try {
        if (options.command == "validate") return commandValidate(options, registry);
        if (options.command == "fields") return commandFields(options, registry);
        return commandRun(options, registry);
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}
