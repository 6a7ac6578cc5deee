#pragma once
// The worker threads that run one instant's tasks (thesis 6.13). Thread 0 is the caller (the
// simulation thread); threads 1..N-1 are workers that sleep between instants. Each thread runs
// the tasks assigned to it in schedule order; a task first waits for the earlier tasks it
// conflicts with (TaskConflicts). A thread with nothing to run helps with the parts of an entry
// point in parts (EntryPoint::parts). Which thread runs what never changes a bit of the result.
// An instant is over when its last task is: the caller never waits for a worker that had no task
// in it (waking one costs a scheduler round trip, on a busy machine more than a cheap instant);
// such a worker helps with parts while it is awake and touches nothing else of the instant.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "kernel/scheduler.h"

namespace leme {

class TaskThreads {
  public:
    TaskThreads() = default;
    ~TaskThreads();
    TaskThreads(const TaskThreads&) = delete;
    TaskThreads& operator=(const TaskThreads&) = delete;

    // Threads in all, the caller's included (at least 1). Between instants only.
    void resize(std::size_t threads);
    std::size_t size() const { return workers_.size() + 1; }

    // Runs `tasks` (schedule order; waits[i] = earlier tasks task i waits for), each on its
    // task's thread, and adds each thread's busy time to busyNs. Returns the entry points
    // dispatched; throws the failure of the earliest task that failed, once all have stopped.
    std::size_t run(const std::vector<Task*>& tasks,
                    const std::vector<std::vector<std::uint32_t>>& waits,
                    std::vector<std::int64_t>& busyNs);

    // One entry point on the calling thread, sharing its parts with idle threads (sequential
    // when there is no other thread).
    static void runEntryPoint(EntryPoint& entryPoint, TaskThreads* helpers);

  private:
    struct Offer {
        EntryPoint* entryPoint = nullptr;
        std::size_t count = 0;
        std::size_t next = 0;  // under offersMutex_
        std::atomic<std::size_t> finished{0};
        std::mutex errorMutex;
        std::size_t errorPart = SIZE_MAX;
        std::string error;
    };
    void workerLoop(std::size_t thread, std::uint64_t seen);
    // The tasks of `thread` in instant `generation` (if it has any), then help until it is over.
    void runThread(std::size_t thread, std::uint64_t generation);
    void runTask(std::size_t index, std::size_t thread);
    void runParts(EntryPoint& entryPoint);
    bool helpOnce();
    void runPart(Offer& offer, std::size_t part);
    void signal();
    bool ready(std::size_t index) const;
    // Until done(), helping with parts meanwhile: spins a little first (a handoff between
    // threads that have a core each costs no system call), then sleeps until something changes.
    template <typename Done>
    void waitFor(Done done, bool help);
    void stopWorkers();

    std::vector<std::thread> workers_;
    std::atomic<std::uint64_t> generation_{0};
    std::atomic<bool> stopping_{false};
    std::atomic<std::uint32_t> changes_{0};  // bumped at every task done, part done, offer
    // Per thread, the generation of the last instant that gave it tasks: a worker reads its list
    // only for that instant, which cannot end without it (so the list stays as it reads it).
    std::unique_ptr<std::atomic<std::uint64_t>[]> work_;
    std::atomic<std::size_t> tasksLeft_{0};

    // This instant's work.
    const std::vector<Task*>* tasks_ = nullptr;
    const std::vector<std::vector<std::uint32_t>>* waits_ = nullptr;
    std::vector<std::vector<std::uint32_t>> lists_;  // per thread, in schedule order
    std::unique_ptr<std::atomic<bool>[]> done_;
    std::size_t doneCapacity_ = 0;
    std::vector<std::string> errors_;      // per task
    std::vector<std::size_t> dispatched_;  // per thread
    std::vector<std::int64_t>* busy_ = nullptr;

    std::mutex offersMutex_;
    std::vector<Offer*> offers_;
    std::atomic<std::size_t> openOffers_{0};  // offers_.size(), read without the lock
};

}  // namespace leme
