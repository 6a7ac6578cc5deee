#include "kernel/simulator.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <stdexcept>
#include <thread>

#include "kernel/path_glob.h"
#include "kernel/scheduler_service.h"

namespace leme {

namespace {
constexpr auto kOverrunTolerance = std::chrono::milliseconds(1);
constexpr auto kCatchUpLimit = std::chrono::milliseconds(500);
}  // namespace

const char* simulatorStateName(SimulatorState state) {
    switch (state) {
        case SimulatorState::Building:
            return "building";
        case SimulatorState::Connecting:
            return "connecting";
        case SimulatorState::Initialising:
            return "initialising";
        case SimulatorState::Standby:
            return "standby";
        case SimulatorState::Executing:
            return "executing";
        case SimulatorState::Storing:
            return "storing";
        case SimulatorState::Restoring:
            return "restoring";
        case SimulatorState::Exiting:
            return "exiting";
    }
    return "building";
}

Simulator::Simulator() : events_(logger_), services_{logger_, time_, events_} {
    logger_.setClock([this] { return time_.simulationTime(); });
}

Simulator::~Simulator() = default;

SimulatorState Simulator::state() const {
    std::lock_guard lock(queueMutex_);
    return state_;
}

void Simulator::setState(SimulatorState next) {
    SimulatorState previous;
    {
        std::lock_guard lock(queueMutex_);
        previous = state_;
        if (previous == next) return;
        state_ = next;
    }
    auto leave = [&](SimulatorState s) -> const char* {
        switch (s) {
            case SimulatorState::Connecting:
                return events::LeaveConnecting;
            case SimulatorState::Initialising:
                return events::LeaveInitialising;
            case SimulatorState::Standby:
                return events::LeaveStandby;
            case SimulatorState::Executing:
                return events::LeaveExecuting;
            case SimulatorState::Storing:
                return events::LeaveStoring;
            case SimulatorState::Restoring:
                return events::LeaveRestoring;
            default:
                return nullptr;
        }
    };
    auto enter = [&](SimulatorState s) -> const char* {
        switch (s) {
            case SimulatorState::Initialising:
                return events::EnterInitialising;
            case SimulatorState::Standby:
                return events::EnterStandby;
            case SimulatorState::Executing:
                return events::EnterExecuting;
            case SimulatorState::Storing:
                return events::EnterStoring;
            case SimulatorState::Restoring:
                return events::EnterRestoring;
            case SimulatorState::Exiting:
                return events::EnterExiting;
            default:
                return nullptr;
        }
    };
    if (const char* e = leave(previous)) events_.emit(e);
    if (const char* e = enter(next)) events_.emit(e);
}

// ---------------------------------------------------------------------------------- building

Model& Simulator::addModel(std::unique_ptr<Model> model) {
    if (state_ != SimulatorState::Building) {
        throw std::logic_error("models can only be added while building");
    }
    if (modelIndex_.count(model->name())) {
        throw std::invalid_argument("instance " + model->name() + " already exists");
    }
    Model& added = *model;
    models_.push_back(std::move(model));
    publishTree(added);
    return added;
}

void Simulator::publishTree(Model& model) {
    model.attach(&services_, {});
    modelIndex_[model.path()] = &model;
    allModels_.push_back(&model);
    Publisher publisher(model);
    model.publish(publisher);
    for (const auto& field : model.fields()) {
        fields_.push_back(field.get());
        fieldIndex_[field->path()] = field.get();
    }
    for (const auto& ep : model.entryPoints()) entryIndex_[ep->path] = ep.get();
    for (const auto& child : model.children()) publishTree(*child);
}

Field* Simulator::findField(const std::string& path) const {
    auto it = fieldIndex_.find(path);
    return it == fieldIndex_.end() ? nullptr : it->second;
}

EntryPoint* Simulator::findEntryPoint(const std::string& path) const {
    auto it = entryIndex_.find(path);
    return it == entryIndex_.end() ? nullptr : it->second;
}

Model* Simulator::findModel(const std::string& path) const {
    auto it = modelIndex_.find(path);
    return it == modelIndex_.end() ? nullptr : it->second;
}

std::vector<Field*> Simulator::fieldsMatching(const std::string& glob) const {
    std::vector<Field*> out;
    for (Field* f : fields_) {
        if (globMatch(glob, f->path())) out.push_back(f);
    }
    return out;
}

void Simulator::configure() {
    for (Model* model : allModels_) model->configure();
    resolveDependencies();
    setState(SimulatorState::Connecting);
}

void Simulator::connect() {
    for (Model* model : allModels_) model->connect();
}

void Simulator::addSchedulerService(std::vector<std::string> taskNames) {
    if (modelIndex_.count(SchedulerService::kName)) {
        throw std::invalid_argument(std::string("instance ") + SchedulerService::kName +
                                    " already exists: the name is the scheduler service's");
    }
    auto service = std::make_unique<SchedulerService>(scheduler_, std::move(taskNames));
    schedulerService_ = service.get();
    addModel(std::move(service));
}

void Simulator::initialise() {
    setState(SimulatorState::Initialising);
    // Inputs see their links' values before the first Initialise that reads them.
    for (Model* model : allModels_) {
        model->prepareInputs();
        model->initialise();
        if (model->canReloadCode()) reloadable_.push_back(model);
    }
    // The scenario's wiring is part of its identity; links made from here on are steering,
    // journaled and kept in snapshots.
    for (const FieldLink& link : links_) scenarioLinks_.push_back("link " + link.text());
    linksFrozen_ = true;
    setState(SimulatorState::Standby);
}

// ---------------------------------------------------------------------------------- steering

Result Simulator::check(const SteeringCommand& command) const {
    Resolved resolved;
    return resolve(command, resolved);
}

Result Simulator::resolve(const SteeringCommand& command, Resolved& out) const {
    if (!command.target.empty() && command.target[0] == '@') {
        const std::string name = command.target.substr(1);
        for (const auto& a : adapters_) {
            if (a->spec().name != name) continue;
            if (command.action == SteeringAction::Unforce) {
                return resolve({command.action, a->spec().target, {}}, out);
            }
            if (!command.needsValue()) {
                return Result::failure("adapter " + command.target + " takes set or force");
            }
            const SteeringAdapter::Transfer t = a->transfer(command.value);
            if (t.outcome == SteeringAdapter::Outcome::Refused) return Result::failure(t.message);
            if (!a->spec().reschedule.empty() && !t.value.items.empty()) {
                // The value is also the task's period: checked as execute() will apply it.
                SteeringCommand reschedule;
                if (Result r = rescheduleCommand(a->spec(), t.value.items.front(), reschedule); !r)
                    return r;
                Resolved task;
                if (Result r = resolveReschedule(reschedule, task); !r) return r;
            }
            return resolve({command.action, a->spec().target, t.value}, out);
        }
        return Result::failure("unknown adapter " + command.target);
    }
    switch (command.action) {
        case SteeringAction::Trigger:
            out.entryPoint = findEntryPoint(command.target);
            if (!out.entryPoint) return Result::failure("unknown entry point " + command.target);
            return Result::success();
        case SteeringAction::Link:
            return resolveLink(command.source, command.target, out.link);
        case SteeringAction::Unlink:
            return resolveUnlink(command.target);
        case SteeringAction::Reschedule:
            return resolveReschedule(command, out);
        case SteeringAction::Assign:
            return resolveAssign(command, out);
        case SteeringAction::Reload:
            out.model = findModel(command.target);
            if (!out.model) return Result::failure("unknown model " + command.target);
            if (!out.model->canReloadCode()) {
                return Result::failure(command.target +
                                       " has no code to reload (a script model has)");
            }
            return Result::success();
        default:
            break;
    }
    auto address = parseFieldAddress(command.target);
    if (!address) return Result::failure("bad field path " + command.target);
    out.field = findField(address->path);
    out.element = address->element;
    if (!out.field) {
        return Result::failure("unknown field " + address->path + suggestField(address->path));
    }
    if (command.action == SteeringAction::Unforce) {
        if (address->element &&
            (*address->element >= out.field->count() || out.field->count() == 1)) {
            return Result::failure(out.field->path() + ": element [" +
                                   std::to_string(*address->element) + "] does not exist");
        }
        return Result::success();
    }
    return out.field->convert(command.value, address->element, out.bytes);
}

std::string Simulator::suggestField(const std::string& path) const {
    // Levenshtein distance, case-insensitive: the closest published path, if it is close.
    auto distance = [](const std::string& a, const std::string& b) {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j) {
                const std::size_t above = row[j];
                const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                                  std::tolower(static_cast<unsigned char>(b[j - 1]));
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
                diagonal = above;
            }
        }
        return row[b.size()];
    };
    const Field* best = nullptr;
    std::size_t bestDistance = path.size() / 3 + 1;
    for (const Field* f : fields_) {
        const std::size_t d = distance(path, f->path());
        if (d < bestDistance) {
            best = f;
            bestDistance = d;
        }
    }
    return best ? "; did you mean " + best->path() + "? (leme-cli fields SCENARIO lists them)"
                : " (leme-cli fields SCENARIO lists them)";
}

Result Simulator::apply(const SteeringCommand& command, Resolved& resolved) {
    switch (command.action) {
        case SteeringAction::Trigger:
            try {
                Scheduler::dispatch(*resolved.entryPoint);
            } catch (const std::exception& e) {
                logger_.error("Simulator", "trigger " + command.target + " failed: " + e.what());
                return Result::failure(command.target + ": " + e.what());
            }
            return Result::success();
        case SteeringAction::Set: {
            Result r = resolved.field->setBytes(resolved.bytes, resolved.element);
            if (!r) return r;
            // A set on a linked input lasts until the link's next copy: every front end says so.
            for (const FieldLink& link : links_) {
                if (link.destination != resolved.field) continue;
                if (resolved.element && !link.writes(*resolved.element)) continue;
                r.message = resolved.field->path() + " is linked from " + link.source->path() +
                            ", which overwrites it before its model's next step; force it, or "
                            "unlink it first";
                break;
            }
            return r;
        }
        case SteeringAction::Force:
            return resolved.field->forceBytes(resolved.bytes, resolved.element);
        case SteeringAction::Unforce:
            return resolved.field->unforce(resolved.element);
        case SteeringAction::Link:
            insertLink(resolved.link);
            return Result::success();
        case SteeringAction::Unlink:
            return removeLinkTo(command.target);
        case SteeringAction::Reschedule:
            return scheduler_.reschedule(resolved.event, resolved.nextTime, command.period);
        case SteeringAction::Assign:
            return scheduler_.assign(*scheduler_.findTask(resolved.taskName), command.thread);
        case SteeringAction::Reload: {  // the model logs why its code did not load
            Result r = resolved.model->reloadCode(command.contentHash, resolved.contentHash);
            // Code that does not load holds the run, to be fixed in the same state (thesis 6.10).
            if (!r) {
                std::lock_guard lock(queueMutex_);
                runRequest_ = RunRequest::Hold;
            }
            return r;
        }
    }
    return Result::failure("unknown command");
}

Result Simulator::executeThroughAdapter(const SteeringCommand& command) {
    SteeringAdapter* adapter = findAdapter(command.target.substr(1));
    if (!adapter) return Result::failure("unknown adapter " + command.target);
    const AdapterSpec& spec = adapter->spec();
    if (command.action == SteeringAction::Unforce) {
        if (Result r = execute({SteeringAction::Unforce, spec.target, {}}); !r) return r;
        if (spec.reschedule.empty()) return Result::success();
        // The field has its value from before the force back: so has the task's period.
        const Field* field = findField(parseFieldAddress(spec.target)->path);
        SteeringCommand again;
        if (Result r = rescheduleCommand(spec, field->valueText(), again); !r) return r;
        return execute(again);
    }
    if (!command.needsValue()) {
        return Result::failure("adapter " + command.target + " takes set or force");
    }
    const SteeringAdapter::Transfer t = adapter->transfer(command.value);
    if (t.outcome == SteeringAdapter::Outcome::Refused) return Result::failure(t.message);
    if (t.outcome == SteeringAdapter::Outcome::HeldBack) {
        logger_.info("Steering", t.message);
        return Result::success(t.message);
    }
    // A value the task cannot take as its period is refused before the field changes.
    SteeringCommand reschedule;
    if (!spec.reschedule.empty()) {
        if (Result r = rescheduleCommand(spec, t.value.items.front(), reschedule); !r) return r;
        Resolved check;
        if (Result r = resolve(reschedule, check); !r) return r;
    }
    // The journal records what reached the field (and the trigger and the reschedule), so a
    // replay needs no adapter.
    if (Result r = execute({command.action, spec.target, t.value}); !r) return r;
    adapter->commit(t.value);
    if (!t.message.empty()) logger_.warning("Steering", t.message);
    if (!spec.reschedule.empty()) {
        if (Result r = execute(reschedule); !r) return r;
    }
    if (!spec.trigger.empty()) {
        if (Result r = execute({SteeringAction::Trigger, spec.trigger, {}}); !r) return r;
    }
    return Result::success(t.message);
}

Result Simulator::rescheduleCommand(const AdapterSpec& spec, const std::string& seconds,
                                    SteeringCommand& out) const {
    double period = 0.0;
    const char* end = seconds.data() + seconds.size();
    auto [ptr, ec] = std::from_chars(seconds.data(), end, period);
    if (ec != std::errc() || ptr != end || !(period > 0.0) || secondsToNanoseconds(period) <= 0) {
        return Result::failure("adapter @" + spec.name + ": " + seconds +
                               " s cannot be the period of task " + spec.reschedule +
                               " (it must be at least 1 ns)");
    }
    out = {};
    out.action = SteeringAction::Reschedule;
    out.target = spec.reschedule;
    out.period = secondsToNanoseconds(period);
    return Result::success();
}

Result Simulator::addAdapter(const AdapterSpec& spec) {
    if (findAdapter(spec.name)) return Result::failure("adapter @" + spec.name + " already exists");
    auto address = parseFieldAddress(spec.target);
    const Field* field = address ? findField(address->path) : nullptr;
    if (!field) return Result::failure("adapter @" + spec.name + ": unknown field " + spec.target);
    if (address->element && (*address->element >= field->count() || field->count() == 1)) {
        return Result::failure("adapter @" + spec.name + ": " + spec.target +
                               " has no such element");
    }
    if (!spec.trigger.empty() && !findEntryPoint(spec.trigger)) {
        return Result::failure("adapter @" + spec.name + ": unknown entry point " + spec.trigger);
    }
    if (!spec.reschedule.empty()) {
        // The value is the task's period: one number, in seconds.
        if (address->element || field->count() != 1 ||
            field->elementKind() != ElementKind::Double) {
            return Result::failure("adapter @" + spec.name + ": reschedule needs a double field " +
                                   "(seconds) to take the period from; " + spec.target +
                                   " is not one");
        }
        Resolved check;
        SteeringCommand probe{SteeringAction::Reschedule, spec.reschedule, {}};
        probe.period = 1'000'000'000;
        if (Result r = resolveReschedule(probe, check); !r) {
            return Result::failure("adapter @" + spec.name + ": " + r.message);
        }
    }
    adapters_.push_back(std::make_unique<SteeringAdapter>(spec));
    return Result::success();
}

Result Simulator::removeAdapter(const std::string& name) {
    const auto before = adapters_.size();
    std::erase_if(adapters_, [&](const auto& a) { return a->spec().name == name; });
    return before == adapters_.size() ? Result::failure("no adapter @" + name) : Result::success();
}

SteeringAdapter* Simulator::findAdapter(const std::string& name) {
    for (auto& a : adapters_) {
        if (a->spec().name == name) return a.get();
    }
    return nullptr;
}

Result Simulator::execute(const SteeringCommand& command) {
    if (!command.target.empty() && command.target[0] == '@') return executeThroughAdapter(command);
    Resolved resolved;
    if (Result r = resolve(command, resolved); !r) return r;
    // Stamped before applying: a reschedule may move the next instant.
    JournalEntry entry{effectiveTime(), command, 0};
    if (command.action == SteeringAction::Reschedule || command.action == SteeringAction::Assign) {
        entry.command.target = resolved.taskName;
    }
    const Result applied = apply(entry.command, resolved);
    if (!applied) return applied;
    // The journal says which code a reload brought in, so a replay can refuse other code.
    if (command.action == SteeringAction::Reload) entry.command.contentHash = resolved.contentHash;
    logger_.info("Steering", formatJournalEntry(entry));
    journal_.push_back(std::move(entry));
    return applied;
}

void Simulator::scheduleJournal(std::vector<JournalEntry> entries, std::string source) {
    replaySource_ = std::move(source);
    std::stable_sort(entries.begin(), entries.end(),
                     [](const JournalEntry& a, const JournalEntry& b) { return a.time < b.time; });
    replay_.assign(entries.begin(), entries.end());
}

std::future<Result> Simulator::post(SteeringCommand command) {
    std::future<Result> future;
    {
        std::lock_guard lock(queueMutex_);
        queue_.emplace_back(PendingSteering{std::move(command), {}});
        future = std::get<PendingSteering>(queue_.back()).promise.get_future();
    }
    queueChanged_.notify_all();
    return future;
}

std::future<Result> Simulator::post(std::function<Result(Simulator&)> task) {
    std::future<Result> future;
    {
        std::lock_guard lock(queueMutex_);
        queue_.emplace_back(PendingTask{std::move(task), {}});
        future = std::get<PendingTask>(queue_.back()).promise.get_future();
    }
    queueChanged_.notify_all();
    return future;
}

void Simulator::post(ControlCommand command) {
    {
        std::lock_guard lock(queueMutex_);
        queue_.emplace_back(command);
    }
    queueChanged_.notify_all();
}

Result Simulator::applyQueued() {
    {
        // Most instants have nothing queued: no deque made (a deque allocates when made).
        std::lock_guard lock(queueMutex_);
        if (queue_.empty()) return Result::success();
    }
    std::deque<Posted> posted;
    {
        std::lock_guard lock(queueMutex_);
        posted.swap(queue_);
    }
    for (Posted& item : posted) {
        if (auto* steering = std::get_if<PendingSteering>(&item)) {
            steering->promise.set_value(execute(steering->command));
        } else if (auto* pending = std::get_if<PendingTask>(&item)) {
            try {
                pending->promise.set_value(pending->task(*this));
            } catch (const std::exception& e) {
                pending->promise.set_value(Result::failure(e.what()));
            }
        } else {
            const ControlCommand& c = std::get<ControlCommand>(item);
            if (c.speed) {
                // Said once: the workbench sends its pace again when it opens and on each run.
                const Speed before = time_.speed();
                time_.setSpeed(*c.speed);
                anchorPace();
                if (before.mode != c.speed->mode || before.factor != c.speed->factor) {
                    logger_.info("Simulator", "speed " + formatSpeed(*c.speed));
                }
                continue;
            }
            std::lock_guard lock(queueMutex_);
            runRequest_ = c.request;
        }
    }
    return Result::success();
}

Result Simulator::applyDueJournal(Nanoseconds instant) {
    while (!replay_.empty() && replay_.front().time <= instant) {
        JournalEntry entry = std::move(replay_.front());
        replay_.pop_front();
        if (Result r = execute(entry.command); !r) {
            return Result::failure(replaySource_ + ":" + std::to_string(entry.line) + ": " +
                                   r.message);
        }
    }
    return Result::success();
}

std::size_t Simulator::addInstantObserver(std::function<void(Nanoseconds)> observer) {
    instantObservers_.push_back(std::move(observer));
    return instantObservers_.size() - 1;
}

void Simulator::removeInstantObserver(std::size_t id) {
    if (id < instantObservers_.size()) instantObservers_[id] = nullptr;
}

// -------------------------------------------------------------------------------------- loop

void Simulator::anchorPace() {
    paceWallAnchor_ = std::chrono::steady_clock::now();
    paceSimAnchor_ = time_.simulationTime();
}

Result Simulator::executeInstant(Nanoseconds time) {
    try {
        scheduler_.runInstant(time);
    } catch (const std::exception& e) {
        logger_.error("Scheduler", std::string("at t=") + formatSeconds(time) + " s: " + e.what());
        return Result::failure(std::string("at t=") + formatSeconds(time) + " s: " + e.what());
    }
    ++instants_;
    if (schedulerService_) schedulerService_->refresh();
    // Breakpoints first, so observers (recorders, keyframes, the GUI's frames) see the
    // breakpoints' memory of this instant and a hit.
    if (!breakpoints_.empty()) {
        if (auto fired = breakpoints_.evaluate()) {
            lastBreak_ = fired;
            lastBreakTime_ = time;
            logger_.event("Breakpoint",
                          fired->name + ": " + fired->rule + " at t=" + formatSeconds(time) + " s");
            std::lock_guard lock(queueMutex_);
            runRequest_ = RunRequest::Hold;
        }
    }
    for (const auto& observer : instantObservers_) {
        if (observer) observer(time);
    }
    // Edited code comes in between this instant and the next, journaled (a failure holds).
    for (Model* model : reloadable_) {
        if (model->codeChanged()) execute({SteeringAction::Reload, model->path(), {}});
    }
    return Result::success();
}

Result Simulator::run(std::optional<Nanoseconds> stopAt) {
    if (state() != SimulatorState::Standby) {
        return Result::failure(std::string("cannot run while ") + simulatorStateName(state()));
    }
    {
        std::lock_guard lock(queueMutex_);
        runRequest_ = RunRequest::Run;
    }
    return loop(stopAt, true);
}

Result Simulator::serve() { return loop(std::nullopt, false); }

Result Simulator::step() {
    if (state() != SimulatorState::Standby) {
        return Result::failure(std::string("cannot step while ") + simulatorStateName(state()));
    }
    {
        std::lock_guard lock(queueMutex_);
        runRequest_ = RunRequest::Step;
    }
    return loop(std::nullopt, true);
}

Nanoseconds Simulator::effectiveTime() const {
    const std::optional<Nanoseconds> next = scheduler_.nextTime();
    return next ? std::max(*next, time_.simulationTime()) : time_.simulationTime();
}

Result Simulator::loop(std::optional<Nanoseconds> stopAt, bool returnWhenHeld) {
    Result outcome = Result::success();
    bool executing = false;
    auto hold = [&] {
        std::lock_guard lock(queueMutex_);
        runRequest_ = RunRequest::Hold;
    };
    // A failure holds the simulation. run()/step() return it; serve() keeps serving (a GUI
    // must still be able to inspect, steer and resume), and its log has the reason.
    auto fail = [&](Result failure) {
        hold();
        if (executing) setState(SimulatorState::Standby);
        executing = false;
        return failure;
    };
    while (true) {
        applyQueued();
        RunRequest request;
        {
            std::lock_guard lock(queueMutex_);
            request = runRequest_;
        }
        if (request == RunRequest::Exit) break;
        const std::optional<Nanoseconds> next = scheduler_.nextTime();
        if (stopAt && (!next || *next > *stopAt)) {
            time_.setSimulationTime(std::max(time_.simulationTime(), *stopAt));
            hold();
            break;
        }
        if (request == RunRequest::Hold) {
            if (executing) {
                setState(SimulatorState::Standby);
                executing = false;
            }
            if (returnWhenHeld) break;
            std::unique_lock lock(queueMutex_);
            queueChanged_.wait(lock, [&] { return !queue_.empty(); });
            continue;
        }
        if (!next) {
            logger_.warning("Simulator", "nothing is scheduled; holding");
            hold();
            continue;
        }
        if (!executing) {
            setState(SimulatorState::Executing);
            executing = true;
            anchorPace();
        }
        const Nanoseconds instant = std::max(*next, time_.simulationTime());
        if (request == RunRequest::Run && time_.speed().mode != SpeedMode::Afap) {
            // Sleep until the wall time of this instant; a command wakes the loop early.
            const auto deadline =
                paceWallAnchor_ +
                std::chrono::nanoseconds(static_cast<std::int64_t>(
                    static_cast<double>(instant - paceSimAnchor_) / time_.speed().factor));
            std::unique_lock lock(queueMutex_);
            if (queueChanged_.wait_until(lock, deadline, [&] { return !queue_.empty(); })) {
                continue;
            }
            lock.unlock();
            const auto late = std::chrono::steady_clock::now() - deadline;
            if (late > kOverrunTolerance) ++overruns_;
            if (late > kCatchUpLimit) anchorPace();  // soft real time: do not race to catch up
        }
        if (outcome = applyDueJournal(instant); !outcome) {
            logger_.error("Simulator", outcome.message);
            if (returnWhenHeld) return fail(outcome);
            fail(outcome);
            continue;
        }
        // A replayed reschedule may have moved the events of this instant later.
        if (scheduler_.nextTime() != next) continue;
        time_.setSimulationTime(instant);
        if (outcome = executeInstant(instant); !outcome) {
            if (returnWhenHeld) return fail(outcome);
            fail(outcome);
            continue;
        }
        if (request == RunRequest::Step) hold();
    }
    bool exiting;
    {
        std::lock_guard lock(queueMutex_);
        exiting = runRequest_ == RunRequest::Exit;
    }
    if (exiting) {
        setState(SimulatorState::Exiting);  // SMP2's Exit is final: the simulator runs no more
    } else if (executing) {
        setState(SimulatorState::Standby);
    }
    return outcome;
}

}  // namespace leme
