#pragma once
// The simulator (SMP2 ISimulator): owns the models and the services, drives the lifecycle, runs
// the scheduler loop, and applies steering commands queued from any thread between scheduler
// events, stamping each with the simulation time into the journal.
//
// Time semantics. The events due at time t bring the models to t; while they run, and after, the
// clock reads t (before the first events it reads 0). A command applied between instants takes
// effect before the next scheduled instant, and that instant's time is the command's stamp in the
// journal. Replaying a journal applies each entry just before the events at its time, so every
// command lands at exactly the same point in the sequence of events, live or replayed.

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "kernel/breakpoint.h"
#include "kernel/event_manager.h"
#include "kernel/field_link.h"
#include "kernel/inspection.h"
#include "kernel/journal.h"
#include "kernel/logger.h"
#include "kernel/model.h"
#include "kernel/scheduler.h"
#include "kernel/steering_adapter.h"
#include "kernel/time_keeper.h"

namespace leme {

enum class SimulatorState {
    Building,
    Connecting,
    Initialising,
    Standby,
    Executing,
    Storing,
    Restoring,
    Exiting
};
const char* simulatorStateName(SimulatorState state);

// What the loop is doing while in Standby/Executing.
enum class RunRequest { Hold, Run, Step, Exit };

struct ControlCommand {
    RunRequest request = RunRequest::Hold;
    std::optional<Speed> speed;  // change the pace (no change to run/hold when set alone)
};

class Simulator {
  public:
    Simulator();
    ~Simulator();
    Simulator(const Simulator&) = delete;
    Simulator& operator=(const Simulator&) = delete;

    // --- Building (Publish happens in addModel, for the model and all its children) ---
    Model& addModel(std::unique_ptr<Model> model);
    Field* findField(const std::string& path) const;
    EntryPoint* findEntryPoint(const std::string& path) const;
    Model* findModel(const std::string& path) const;
    const std::vector<Field*>& fields() const { return fields_; }  // in publication order
    std::vector<Field*> fieldsMatching(const std::string& glob) const;
    // For a path that names no field: "; did you mean X? (leme-cli fields ...)".
    std::string suggestField(const std::string& path) const;
    const std::vector<std::unique_ptr<Model>>& models() const { return models_; }

    void configure();  // Building -> Connecting (models' Configure; declared dependencies checked)
    // Links: "A.X -> B.Y" whole fields, or one element each ("A.X[1] -> B.Y[0]"). Refused, with
    // the reason, for a kind, type or size mismatch or an input element that is already linked.
    // After Initialise they are journaled steering commands (link/unlink through execute()).
    Result addLink(const std::string& sourcePath, const std::string& destinationPath);
    // Removes the links into a field ("B.Y": all of them; "B.Y[0]": that element's).
    Result removeLinkTo(const std::string& destinationPath);
    const FieldLink* linkTo(const Field* destination) const;  // the first link into it
    const std::vector<FieldLink>& links() const { return links_; }
    // Changes whenever the links do (a command, a replayed journal, a restore), for viewers.
    std::uint64_t linksRevision() const { return linksRevision_; }

    // --- Dependencies: declared by the models, plus the links ---
    // What `field` feeds directly: the outputs its model declares as computed from it, and the
    // inputs its links write. In declaration and link order.
    std::vector<const Field*> directDependents(const Field& field) const;
    // What `field` is computed from directly: declared sources and the link into it.
    std::vector<const Field*> directSources(const Field& field) const;
    // Everything `field` affects, directly or through links, in breadth-first order.
    std::vector<const Field*> affectedBy(const Field& field) const;
    void connect();  // models' Connect
    // The Scheduler service's fields (kernel/scheduler_service.h), one set per task named: while
    // building, like a model. Throws if a model already has its name.
    void addSchedulerService(std::vector<std::string> taskNames);
    void initialise();  // Initialising -> Standby (models' Initialise)

    // The first model that answers `topic` (kernel/inspection.h) fills `table`; false if none.
    // On the simulation thread.
    bool inspect(const std::string& topic, InspectionTable& table) const;

    // --- Services ---
    Logger& logger() { return logger_; }
    EventManager& events() { return events_; }
    TimeKeeper& timeKeeper() { return time_; }
    const TimeKeeper& timeKeeper() const { return time_; }
    Scheduler& scheduler() { return scheduler_; }
    const Scheduler& scheduler() const { return scheduler_; }
    Nanoseconds simulationTime() const { return time_.simulationTime(); }
    SimulatorState state() const;

    // --- Steering, on the simulation thread (or before the loop runs) ---
    // Validates and applies; journals it when applied. Never half-applies.
    Result execute(const SteeringCommand& command);
    // Validates without applying.
    Result check(const SteeringCommand& command) const;
    const std::vector<JournalEntry>& journal() const { return journal_; }
    // Entries to apply when the clock reaches their times (replay of a recorded journal).
    // `source` names where they came from, for the message when one fails at its time.
    void scheduleJournal(std::vector<JournalEntry> entries, std::string source = "journal");

    // --- Steering adapters (commands address them as "@Name") ---
    Result addAdapter(const AdapterSpec& spec);
    Result removeAdapter(const std::string& name);
    SteeringAdapter* findAdapter(const std::string& name);
    const std::vector<std::unique_ptr<SteeringAdapter>>& adapters() const { return adapters_; }

    // --- Breakpoints, checked after every instant ---
    BreakpointSet& breakpoints() { return breakpoints_; }
    // The breakpoint that held the run last, and when; cleared by clearLastBreak().
    const std::optional<BreakpointSet::Hit>& lastBreak() const { return lastBreak_; }
    void clearLastBreak() { lastBreak_.reset(); }
    Nanoseconds lastBreakTime() const { return lastBreakTime_; }

    // --- Snapshots (call between instants, on the simulation thread) ---
    // A fingerprint of the scenario's structure (models, types, fields, tasks): a snapshot
    // restores only into a simulator with the same one.
    std::uint64_t identity() const;
    void storeState(StateWriter& writer) const;
    // Restores a payload made by storeState; on any error the simulation is left as it was.
    Result restoreState(const std::byte* data, std::size_t size);

    // --- From any thread ---
    std::future<Result> post(SteeringCommand command);
    void post(ControlCommand command);
    // Runs `task` on the simulation thread between instants (store, restore, breakpoints...).
    std::future<Result> post(std::function<Result(Simulator&)> task);

    // --- The loop ---
    // Runs every instant up to and including `stopAt` (the clock then reads stopAt). Returns
    // early when held (a Hold request or a breakpoint) or on Exit. Returns failure if an entry
    // point threw (the simulation is then held in Standby).
    Result run(std::optional<Nanoseconds> stopAt);
    // Runs the events of the next scheduled time, then holds.
    Result step();
    // The loop for a worker thread: starts as requested by posted commands (held at first) and
    // returns on an Exit request.
    Result serve();

    // Called with the instant's time just after the events due at that time have run.
    std::size_t addInstantObserver(std::function<void(Nanoseconds)> observer);
    void removeInstantObserver(std::size_t id);

    std::uint64_t overruns() const { return overruns_; }
    std::uint64_t instantsExecuted() const { return instants_; }

  private:
    struct PendingSteering {
        SteeringCommand command;
        std::promise<Result> promise;
    };
    struct PendingTask {
        std::function<Result(Simulator&)> task;
        std::promise<Result> promise;
    };
    // Steering, tasks and control share one queue, applied in the order posted.
    using Posted = std::variant<PendingSteering, PendingTask, ControlCommand>;

    // A command resolved once: its field, element and converted bytes, its entry point, its
    // link or its task's new schedule. Applying it parses nothing again.
    struct Resolved {
        Field* field = nullptr;
        std::optional<std::size_t> element;
        std::vector<std::byte> bytes;
        EntryPoint* entryPoint = nullptr;
        FieldLink link;
        EventId event = 0;
        Nanoseconds nextTime = 0;
        std::string taskName;
        Model* model = nullptr;  // Reload: the model, and the hash of the code it loaded
        std::string contentHash;
    };
    Result resolve(const SteeringCommand& command, Resolved& out) const;
    Result resolveLink(const std::string& sourcePath, const std::string& destinationPath,
                       FieldLink& out) const;
    Result resolveUnlink(const std::string& destinationPath) const;
    Result resolveReschedule(const SteeringCommand& command, Resolved& out) const;
    Result resolveAssign(const SteeringCommand& command, Resolved& out) const;
    // The task a command names: a task's name, or a model's that has one task of its own.
    Result findTaskNamed(const std::string& name, const Task*& out) const;
    Result apply(const SteeringCommand& command, Resolved& resolved);
    void insertLink(const FieldLink& link);
    void replaceLinks(const std::vector<FieldLink>& links);
    void resolveDependencies();
    Result executeThroughAdapter(const SteeringCommand& command);
    // The `reschedule TASK SECONDS` an adapter's reschedule option sends for a value.
    Result rescheduleCommand(const AdapterSpec& spec, const std::string& seconds,
                             SteeringCommand& out) const;
    void applyState(StateReader& reader);

    void publishTree(Model& model);
    void setState(SimulatorState state);
    Result applyQueued();
    Result applyDueJournal(Nanoseconds instant);
    // The stamp of a command applied now: the time of the next instant it will first affect.
    Nanoseconds effectiveTime() const;
    Result executeInstant(Nanoseconds time);
    Result loop(std::optional<Nanoseconds> stopAt, bool returnWhenHeld);
    void anchorPace();

    Logger logger_;
    EventManager events_;
    TimeKeeper time_;
    Scheduler scheduler_;
    Services services_;
    SimulatorState state_ = SimulatorState::Building;

    std::vector<std::unique_ptr<Model>> models_;
    std::map<std::string, Model*> modelIndex_;
    std::vector<Model*> allModels_;   // parents before children, in declaration order
    std::vector<Model*> reloadable_;  // models with code that can change while running
    class SchedulerService* schedulerService_ = nullptr;
    std::vector<Field*> fields_;
    std::map<std::string, Field*> fieldIndex_;
    std::map<std::string, EntryPoint*> entryIndex_;
    std::vector<FieldLink> links_;
    std::vector<std::string> scenarioLinks_;  // the links as the scenario made them (identity)
    bool linksFrozen_ = false;                // set at Initialise: later links are steering
    std::uint64_t linksRevision_ = 0;
    std::vector<std::pair<const Field*, const Field*>> declaredEdges_;  // source -> output

    std::vector<JournalEntry> journal_;
    std::deque<JournalEntry> replay_;
    std::string replaySource_ = "journal";
    std::vector<std::function<void(Nanoseconds)>> instantObservers_;

    mutable std::mutex queueMutex_;
    std::condition_variable queueChanged_;
    std::deque<Posted> queue_;
    std::vector<std::unique_ptr<SteeringAdapter>> adapters_;
    BreakpointSet breakpoints_;
    std::optional<BreakpointSet::Hit> lastBreak_;
    Nanoseconds lastBreakTime_ = 0;
    RunRequest runRequest_ = RunRequest::Hold;

    std::chrono::steady_clock::time_point paceWallAnchor_;
    Nanoseconds paceSimAnchor_ = 0;
    std::uint64_t overruns_ = 0;
    std::uint64_t instants_ = 0;
};

}  // namespace leme
