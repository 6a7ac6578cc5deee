#pragma once
// Simulation-time events (SMP2 IScheduler): each event runs a task, an ordered list of entry
// points, first at a time, then every period, a number of times or for ever. Events due at the
// same time run in the order they were scheduled, so results never depend on heap order.

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/entry_point.h"
#include "kernel/result.h"
#include "kernel/sim_time.h"

namespace leme {

// Wall-clock processing time of a task's runs (thesis 6.13 balances threads on it). Measured,
// never part of the simulation state: snapshots, journals and results do not depend on it.
struct TaskTiming {
    std::uint64_t runs = 0;
    std::int64_t lastNs = 0;
    std::int64_t maxNs = 0;
    std::int64_t totalNs = 0;
    double meanNs() const { return runs ? double(totalNs) / double(runs) : 0.0; }
    void record(std::int64_t ns) {
        lastNs = ns;
        maxNs = std::max(maxNs, ns);
        totalNs += ns;
        ++runs;
    }
};

struct Task {
    std::string name;
    std::vector<EntryPoint*> entryPoints;
    TaskTiming timing;
    std::size_t thread = 0;  // the thread it runs on (0: the simulation thread)
};

// An entry point threw: its path and message, and how many entry points ran in the instant.
class TaskFailure : public std::runtime_error {
  public:
    TaskFailure(const std::string& message, std::size_t count)
        : std::runtime_error(message), dispatched(count) {}
    std::size_t dispatched;
};

class TaskConflicts;
class TaskThreads;

using EventId = std::int64_t;

struct ScheduledEvent {
    EventId id = 0;
    Task* task = nullptr;
    Nanoseconds nextTime = 0;
    Nanoseconds period = 0;
    std::int64_t repeat = -1;  // runs left after the next one; -1 = for ever (SMP2's repeat)
};

class Scheduler {
  public:
    Scheduler();
    ~Scheduler();
    Scheduler(const Scheduler&) = delete;
    Scheduler& operator=(const Scheduler&) = delete;

    Task& addTask(std::string name, std::vector<EntryPoint*> entryPoints);
    Task* findTask(const std::string& name);
    const std::vector<std::unique_ptr<Task>>& tasks() const { return tasks_; }

    // First run at `firstTime`; `repeat` further runs every `period` (-1: for ever).
    // A repeating event needs a positive period.
    EventId schedule(Task& task, Nanoseconds firstTime, Nanoseconds period, std::int64_t repeat);
    bool remove(EventId id);
    Result reschedule(EventId id, Nanoseconds nextTime, Nanoseconds period);
    const ScheduledEvent* find(EventId id) const;

    std::optional<Nanoseconds> nextTime() const;
    // Runs every event due at `time`, each entry point after its model's inputs are prepared,
    // and queues the next occurrences. Returns the number of entry points dispatched.
    std::size_t runInstant(Nanoseconds time);
    std::uint64_t dispatchCount() const { return dispatches_; }
    std::vector<ScheduledEvent> pending() const;
    EventId nextEventId() const { return nextId_; }
    // Snapshots: replaces the queue (events refer to tasks of this scheduler).
    void replacePending(const std::vector<ScheduledEvent>& events, EventId nextId);

    // Runs one entry point as the scheduler would (its parts one after the other).
    static void dispatch(EntryPoint& entryPoint);

    // --- Threads (thesis 6.13; docs/design.md, "Threads") ---
    // Thread 0 is the caller's; tasks run on the thread assigned to them, and the results are
    // the same bits whatever the assignment and the count. Between instants only.
    static constexpr std::size_t kMaxThreads = 16;
    std::size_t threadCount() const;
    void setThreadCount(std::size_t count);  // 1 .. kMaxThreads
    // A thread number not yet made makes the threads up to it.
    Result assign(Task& task, std::size_t thread);
    // The links changed: which tasks wait for which is worked out again.
    void topologyChanged();
    // Busy time of each thread per instant, and the wall time of the whole instant.
    const std::vector<TaskTiming>& threadTiming() const { return threadTiming_; }
    const TaskTiming& instantTiming() const { return instantTiming_; }

  private:
    void pushHeap(const ScheduledEvent& event);
    std::size_t runDue();
    std::unique_ptr<TaskConflicts> conflicts_;
    std::unique_ptr<TaskThreads> threads_;
    std::vector<Task*> dueTasks_;
    std::vector<Task*> plannedTasks_;  // the due tasks `waits_` was worked out for
    std::vector<std::vector<std::uint32_t>> waits_;
    std::vector<std::int64_t> busyNs_;
    std::vector<TaskTiming> threadTiming_;
    TaskTiming instantTiming_;
    std::vector<std::unique_ptr<Task>> tasks_;
    std::vector<ScheduledEvent> heap_;  // min-heap on (nextTime, id)
    std::vector<ScheduledEvent> dueNow_;
    EventId nextId_ = 1;
    std::uint64_t dispatches_ = 0;
};

}  // namespace leme
