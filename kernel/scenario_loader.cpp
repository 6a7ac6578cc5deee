#include "kernel/scenario_loader.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "kernel/model_registry.h"
#include "kernel/scenario_parser.h"
#include "kernel/scheduler_service.h"

namespace leme {

namespace {

using Kind = ScenarioStatement::Kind;

// The default epoch when a scenario names none: J2000.0 (2000-01-01T12:00:00 TT is 11:58:55.816
// UTC; the round UTC noon is what users type).
constexpr const char* kDefaultEpoch = "2000-01-01T12:00:00Z";

class Builder {
  public:
    Builder(const ParsedScenario& parsed, const ModelRegistry& registry,
            const ScenarioOptions& options, std::vector<std::string>& errors)
        : parsed_(parsed), registry_(registry), options_(options), errors_(errors) {}

    std::unique_ptr<Simulator> build() {
        sim_ = std::make_unique<Simulator>();
        // Each phase reports all its errors; a phase with errors stops the build.
        if (!phaseTime() || !phaseModels() || !phaseService() || !phaseParameters()) return nullptr;
        sim_->configure();
        if (!phaseLinks()) return nullptr;
        sim_->connect();
        if (!phaseSchedule() || !phaseThreads()) return nullptr;
        sim_->initialise();
        if (!phaseForcings() || !phaseSteering()) return nullptr;
        return std::move(sim_);
    }

  private:
    void error(const SourceLocation& where, const std::string& message) {
        errors_.push_back(formatError(where, message));
    }
    static std::string at(const SourceLocation& where) {
        return where.file + ":" + std::to_string(where.line);
    }

    bool phaseTime() {
        const std::size_t before = errors_.size();
        TaiNanoseconds epoch = *parseUtc(kDefaultEpoch);
        std::optional<TaiNanoseconds> missionStart;
        for (const auto& st : parsed_.statements) {
            if (st.kind != Kind::Epoch && st.kind != Kind::MissionStart) continue;
            auto value = parseUtc(st.tokens[0].text);
            if (!value) {
                error(st.tokens[0].where, "bad UTC time \"" + st.tokens[0].text +
                                              "\" (expected like 2014-03-20T12:00:00Z)");
                continue;
            }
            (st.kind == Kind::Epoch ? epoch : missionStart.emplace()) = *value;
        }
        if (options_.epoch) epoch = *options_.epoch;
        // The mission time, epoch time minus mission start, is int64 nanoseconds too.
        Nanoseconds missionTime = 0;
        if (missionStart && __builtin_sub_overflow(epoch, *missionStart, &missionTime)) {
            for (const auto& st : parsed_.statements) {
                if (st.kind == Kind::MissionStart) {
                    error(st.tokens[0].where,
                          "mission_start is more than 292 years from the epoch");
                }
            }
            return false;
        }
        sim_->timeKeeper().setEpoch(epoch);
        sim_->timeKeeper().setMissionStart(missionStart.value_or(epoch));
        return errors_.size() == before;
    }

    bool phaseModels() {
        const std::size_t before = errors_.size();
        std::map<std::string, SourceLocation> declared;
        for (const auto& st : parsed_.statements) {
            if (st.kind != Kind::Model) continue;
            const Token& name = st.tokens[0];
            const Token& type = st.tokens[1];
            if (auto it = declared.find(name.text); it != declared.end()) {
                error(name.where, "duplicate instance " + name.text + " (first declared at " +
                                      at(it->second) + ")");
                continue;
            }
            if (name.text.find_first_of("./[] ") != std::string::npos) {
                error(name.where, "instance name " + name.text + " may not contain . / [ ]");
                continue;
            }
            auto model = registry_.create(type.text, name.text);
            if (!model) {
                std::string known;
                for (const auto& n : registry_.typeNames())
                    known += (known.empty() ? "" : ", ") + n;
                error(type.where, "unknown model type " + type.text + " (known: " + known + ")");
                continue;
            }
            if (!describe(*model, st)) continue;
            try {
                sim_->addModel(std::move(model));
                declared[name.text] = name.where;
            } catch (const std::exception& e) {
                error(type.where, std::string("model failed to publish: ") + e.what());
            }
        }
        return errors_.size() == before;
    }

    // The block's description lines, for a type that reads them (before it publishes).
    bool describe(Model& model, const ScenarioStatement& st) {
        auto* described = dynamic_cast<ScenarioDescribed*>(&model);
        if (described && !preview(*described, st)) return false;
        if (st.description.empty()) return true;
        if (!described) {
            for (const DescriptionLine& line : st.description) {
                error(line.size() > 1 ? line[1].where : line[0].where, "expected FIELD = VALUE");
            }
            return false;
        }
        std::vector<DescriptionError> problems;
        try {
            problems = described->describe(st.description, st.where);
        } catch (const std::exception& e) {
            problems.push_back({st.where, e.what()});
        }
        for (const DescriptionError& p : problems) error(p.where, p.message);
        return problems.empty();
    }

    // The instance's sets, for a type whose fields depend on them (before it publishes).
    bool preview(ScenarioDescribed& described, const ScenarioStatement& block) {
        const std::string instance = block.tokens[0].text;
        std::vector<const ScenarioStatement*> sets;
        for (const auto& st : parsed_.statements) {
            if (st.kind == Kind::Set && st.tokens[0].text.starts_with(instance + ".")) {
                sets.push_back(&st);
            }
        }
        std::vector<DescriptionError> problems;
        try {
            problems = described.preview(sets, block.where);
        } catch (const std::exception& e) {
            problems.push_back({block.where, e.what()});
        }
        for (const DescriptionError& p : problems) error(p.where, p.message);
        return problems.empty();
    }

    // Parameters and initial values: in file order, so a later set (a variant) wins.
    bool phaseParameters() {
        const std::size_t before = errors_.size();
        for (const auto& st : parsed_.statements) {
            if (st.kind != Kind::Set && st.kind != Kind::Force) continue;
            const Token& path = st.tokens[0];
            auto address = parseFieldAddress(path.text);
            Field* field = address ? sim_->findField(address->path) : nullptr;
            if (!field) {
                error(path.where, "unknown field " + (address ? address->path : path.text));
                continue;
            }
            if (st.kind == Kind::Force) {
                if (Result r = field->check(st.value, address->element); !r) {
                    error(st.valueWhere, r.message);
                }
                continue;  // applied after Initialise
            }
            if (Result r = field->set(st.value, address->element); !r)
                error(st.valueWhere, r.message);
        }
        return errors_.size() == before;
    }

    bool phaseLinks() {
        const std::size_t before = errors_.size();
        for (const auto& st : parsed_.statements) {
            if (st.kind == Kind::Link) {
                const Token& src = st.tokens[0];
                const Token& dst = st.tokens[1];
                // Either end may be one element ("Bar.Thermal_Y_Temperature[24]").
                auto known = [&](const std::string& text) {
                    auto address = parseFieldAddress(text);
                    return address && sim_->findField(address->path);
                };
                if (!known(src.text)) {
                    error(src.where, "unknown field " + src.text);
                } else if (!known(dst.text)) {
                    error(dst.where, "unknown field " + dst.text);
                } else if (Result r = sim_->addLink(src.text, dst.text); !r) {
                    error(st.where, r.message);
                }
            } else if (st.kind == Kind::Unlink) {
                if (Result r = sim_->removeLinkTo(st.tokens[0].text); !r) {
                    error(st.tokens[0].where, r.message);
                }
            }
        }
        return errors_.size() == before;
    }

    bool phaseSchedule() {
        const std::size_t before = errors_.size();
        std::map<std::string, SourceLocation> taskDeclared;
        for (const auto& st : parsed_.statements) {
            if (st.kind == Kind::Task) {
                const Token& name = st.tokens[0];
                if (auto it = taskDeclared.find(name.text); it != taskDeclared.end()) {
                    error(name.where, "duplicate task " + name.text + " (first declared at " +
                                          at(it->second) + ")");
                    continue;
                }
                std::vector<EntryPoint*> entries;
                bool ok = true;
                for (std::size_t i = 1; i < st.tokens.size(); ++i) {
                    EntryPoint* ep = sim_->findEntryPoint(st.tokens[i].text);
                    if (!ep) {
                        error(st.tokens[i].where, "unknown entry point " + st.tokens[i].text);
                        ok = false;
                    }
                    entries.push_back(ep);
                }
                if (entries.empty()) {
                    error(name.where, "task " + name.text + " has no entry points");
                    ok = false;
                }
                taskDeclared[name.text] = name.where;
                if (ok) sim_->scheduler().addTask(name.text, std::move(entries));
            } else if (st.kind == Kind::Schedule) {
                const Token& task = st.tokens[0];
                Task* found = sim_->scheduler().findTask(task.text);
                if (!found) {
                    if (!taskDeclared.count(task.text)) {
                        error(task.where, "unknown task " + task.text);
                    }
                    continue;
                }
                sim_->scheduler().schedule(*found, st.offset, st.period, st.repeat);
            }
        }
        return errors_.size() == before;
    }

    // The Scheduler service, with fields for each task the scenario declares (made later).
    bool phaseService() {
        std::vector<std::string> tasks;
        for (const auto& st : parsed_.statements) {
            if (st.kind == Kind::Task &&
                std::find(tasks.begin(), tasks.end(), st.tokens[0].text) == tasks.end()) {
                tasks.push_back(st.tokens[0].text);
            }
        }
        try {
            sim_->addSchedulerService(std::move(tasks));
        } catch (const std::exception& e) {
            SourceLocation where =
                parsed_.statements.empty() ? SourceLocation{} : parsed_.statements[0].where;
            for (const auto& st : parsed_.statements) {
                if (st.kind == Kind::Model && st.tokens[0].text == SchedulerService::kName) {
                    where = st.tokens[0].where;
                }
            }
            error(where, e.what());
            return false;
        }
        return true;
    }

    // The thread count, then each task's thread (a higher one makes the threads up to it).
    bool phaseThreads() {
        std::size_t threads = 1;
        for (const auto& st : parsed_.statements) {
            if (st.kind == Kind::Threads) threads = st.threads;  // the last one wins
        }
        sim_->scheduler().setThreadCount(options_.threads.value_or(threads));
        for (const auto& st : parsed_.statements) {
            if (st.kind != Kind::Schedule || st.thread == 0) continue;
            if (Task* task = sim_->scheduler().findTask(st.tokens[0].text)) {
                sim_->scheduler().assign(*task, st.thread);
            }
        }
        return true;
    }

    bool phaseForcings() {
        const std::size_t before = errors_.size();
        for (const auto& st : parsed_.statements) {
            if (st.kind != Kind::Force) continue;
            auto address = parseFieldAddress(st.tokens[0].text);
            Field* field = sim_->findField(address->path);
            if (Result r = field->force(st.value, address->element); !r) {
                error(st.valueWhere, r.message);
            }
        }
        return errors_.size() == before;
    }

    // Adapters (thesis Fig 5.11) and breakpoints.
    bool phaseSteering() {
        const std::size_t before = errors_.size();
        for (const auto& st : parsed_.statements) {
            if (st.kind == Kind::Adapter) {
                std::vector<std::string> words;
                for (const auto& t : st.tokens) words.push_back(t.text);
                AdapterSpec spec;
                std::size_t bad = 0;
                std::string message;
                if (!parseAdapterSpec(words, spec, bad, message)) {
                    error(st.tokens[std::min(bad, st.tokens.size() - 1)].where, message);
                } else if (Result r = sim_->addAdapter(spec); !r) {
                    error(st.tokens[2].where, r.message);
                }
            } else if (st.kind == Kind::Breakpoint) {
                Breakpoint breakpoint;
                breakpoint.name = st.tokens[0].text;
                breakpoint.requireAll = st.tokens[1].text == "all";
                bool ok = true;
                for (std::size_t i = 2; i < st.tokens.size(); ++i) {
                    BreakRule rule;
                    std::string message;
                    if (!parseBreakRule(st.tokens[i].text, rule, message)) {
                        error(st.tokens[i].where, message);
                        ok = false;
                    } else {
                        breakpoint.rules.push_back(rule);
                    }
                }
                if (!ok) continue;
                if (Result r = sim_->breakpoints().add(breakpoint, *sim_); !r) {
                    error(st.tokens.size() > 2 ? st.tokens[2].where : st.where, r.message);
                }
            }
        }
        return errors_.size() == before;
    }

    const ParsedScenario& parsed_;
    const ModelRegistry& registry_;
    const ScenarioOptions& options_;
    std::vector<std::string>& errors_;
    std::unique_ptr<Simulator> sim_;
};

}  // namespace

std::string scenarioMainFile(const std::string& folderOrFile) {
    namespace fs = std::filesystem;
    if (fs::is_directory(folderOrFile)) return (fs::path(folderOrFile) / "scenario.leme").string();
    return folderOrFile;
}

LoadedScenario loadScenario(const std::string& folderOrFile, const ModelRegistry& registry,
                            const ScenarioOptions& options) {
    LoadedScenario result;
    result.mainFile = scenarioMainFile(folderOrFile);
    // A folder is a scenario when it holds a scenario.leme; say so rather than "cannot open".
    std::error_code ec;
    if (result.mainFile != folderOrFile &&
        !std::filesystem::exists(std::filesystem::symlink_status(result.mainFile, ec))) {
        result.errors.push_back(result.mainFile +
                                ": error: cannot open scenario file: " + folderOrFile +
                                " is a folder without a scenario.leme (a scenario is a folder "
                                "holding scenario.leme, or a .leme file)");
        return result;
    }
    ParsedScenario parsed;
    if (!parseScenarioFile(result.mainFile, parsed, result.errors)) return result;
    result.files = parsed.files;
    try {
        result.simulator = Builder(parsed, registry, options, result.errors).build();
    } catch (const std::exception& e) {
        result.errors.push_back(result.mainFile + ": error: " + e.what());
        result.simulator.reset();
    }
    if (!result.errors.empty()) result.simulator.reset();
    return result;
}

}  // namespace leme
