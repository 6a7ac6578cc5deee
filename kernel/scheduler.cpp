#include "kernel/scheduler.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "kernel/model.h"
#include "kernel/task_conflicts.h"
#include "kernel/task_threads.h"

namespace leme {

namespace {
using Clock = std::chrono::steady_clock;

std::int64_t nanosecondsSince(Clock::time_point start) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
}

// std heap functions build a max-heap: "later" events compare as smaller priority.
bool later(const ScheduledEvent& a, const ScheduledEvent& b) {
    return a.nextTime != b.nextTime ? a.nextTime > b.nextTime : a.id > b.id;
}
}  // namespace

Scheduler::Scheduler()
    : conflicts_(std::make_unique<TaskConflicts>()),
      threads_(std::make_unique<TaskThreads>()),
      threadTiming_(1) {}

Scheduler::~Scheduler() = default;

std::size_t Scheduler::threadCount() const { return threads_->size(); }

void Scheduler::setThreadCount(std::size_t count) {
    // Never fewer than a task's thread: every task's thread exists.
    for (const auto& task : tasks_) count = std::max(count, task->thread + 1);
    count = std::clamp<std::size_t>(count, 1, kMaxThreads);
    threads_->resize(count);
    threadTiming_.resize(count);
}

Result Scheduler::assign(Task& task, std::size_t thread) {
    if (thread >= kMaxThreads) {
        return Result::failure("task " + task.name + ": thread " + std::to_string(thread) +
                               " is beyond the last one, " + std::to_string(kMaxThreads - 1));
    }
    if (thread >= threadCount()) setThreadCount(thread + 1);
    task.thread = thread;
    return Result::success();
}

void Scheduler::topologyChanged() {
    conflicts_->invalidate();
    plannedTasks_.clear();
}

Task& Scheduler::addTask(std::string name, std::vector<EntryPoint*> entryPoints) {
    tasks_.push_back(std::make_unique<Task>(Task{std::move(name), std::move(entryPoints), {}, 0}));
    return *tasks_.back();
}

Task* Scheduler::findTask(const std::string& name) {
    for (auto& t : tasks_) {
        if (t->name == name) return t.get();
    }
    return nullptr;
}

EventId Scheduler::schedule(Task& task, Nanoseconds firstTime, Nanoseconds period,
                            std::int64_t repeat) {
    if (repeat != 0 && period <= 0) {
        throw std::invalid_argument("task " + task.name + ": a repeating event needs a period > 0");
    }
    ScheduledEvent event{nextId_++, &task, firstTime, period, repeat};
    pushHeap(event);
    return event.id;
}

void Scheduler::pushHeap(const ScheduledEvent& event) {
    heap_.push_back(event);
    std::push_heap(heap_.begin(), heap_.end(), later);
}

bool Scheduler::remove(EventId id) {
    auto it = std::find_if(heap_.begin(), heap_.end(),
                           [&](const ScheduledEvent& e) { return e.id == id; });
    if (it == heap_.end()) return false;
    heap_.erase(it);
    std::make_heap(heap_.begin(), heap_.end(), later);
    return true;
}

Result Scheduler::reschedule(EventId id, Nanoseconds nextTime, Nanoseconds period) {
    auto it = std::find_if(heap_.begin(), heap_.end(),
                           [&](const ScheduledEvent& e) { return e.id == id; });
    if (it == heap_.end()) return Result::failure("event " + std::to_string(id) + " not found");
    if (it->repeat != 0 && period <= 0) {
        return Result::failure("task " + it->task->name + ": a repeating event needs a period > 0");
    }
    it->nextTime = nextTime;
    it->period = period;
    std::make_heap(heap_.begin(), heap_.end(), later);
    return Result::success();
}

const ScheduledEvent* Scheduler::find(EventId id) const {
    for (const auto& e : heap_) {
        if (e.id == id) return &e;
    }
    return nullptr;
}

std::optional<Nanoseconds> Scheduler::nextTime() const {
    if (heap_.empty()) return std::nullopt;
    return heap_.front().nextTime;
}

void Scheduler::dispatch(EntryPoint& entryPoint) {
    TaskThreads::runEntryPoint(entryPoint, nullptr);
}

std::size_t Scheduler::runInstant(Nanoseconds time) {
    dueNow_.clear();
    // Events left in the past (rescheduled behind the clock) run now rather than never.
    while (!heap_.empty() && heap_.front().nextTime <= time) {
        std::pop_heap(heap_.begin(), heap_.end(), later);
        dueNow_.push_back(heap_.back());
        heap_.pop_back();
    }
    // Requeue first, so an entry point that throws leaves the schedule whole.
    for (const ScheduledEvent& event : dueNow_) {
        if (event.repeat != 0) {
            ScheduledEvent next = event;
            next.nextTime = std::max(event.nextTime, time) + event.period;
            if (next.repeat > 0) --next.repeat;
            pushHeap(next);
        }
    }
    const Clock::time_point started = threadCount() == 1 ? Clock::time_point{} : Clock::now();
    busyNs_.assign(threadCount(), 0);
    std::size_t count = 0;
    try {
        count = runDue();
    } catch (const TaskFailure& failure) {
        dispatches_ += failure.dispatched;
        throw std::runtime_error(failure.what());
    }
    // One thread: the instant is its tasks, already timed (no clock read more).
    instantTiming_.record(threadCount() == 1 ? busyNs_[0] : nanosecondsSince(started));
    for (std::size_t k = 0; k < threadTiming_.size() && k < busyNs_.size(); ++k) {
        threadTiming_[k].record(busyNs_[k]);
    }
    dispatches_ += count;
    return count;
}

std::size_t Scheduler::runDue() {
    if (threadCount() == 1) {
        // One thread: the schedule order itself, with nothing to wait for.
        std::size_t count = 0;
        for (const ScheduledEvent& event : dueNow_) {
            const Clock::time_point started = Clock::now();
            for (EntryPoint* ep : event.task->entryPoints) {
                try {
                    dispatch(*ep);
                } catch (const std::exception& e) {
                    throw TaskFailure(ep->path + ": " + e.what(), count);
                }
                ++count;
            }
            const std::int64_t elapsed = nanosecondsSince(started);
            event.task->timing.record(elapsed);
            busyNs_[0] += elapsed;
        }
        return count;
    }
    dueTasks_.clear();
    for (const ScheduledEvent& event : dueNow_) dueTasks_.push_back(event.task);
    if (dueTasks_ != plannedTasks_) {
        conflicts_->waits(dueTasks_, waits_);
        plannedTasks_ = dueTasks_;
    }
    return threads_->run(dueTasks_, waits_, busyNs_);
}

void Scheduler::replacePending(const std::vector<ScheduledEvent>& events, EventId nextId) {
    heap_ = events;
    std::make_heap(heap_.begin(), heap_.end(), later);
    nextId_ = nextId;
}

std::vector<ScheduledEvent> Scheduler::pending() const {
    std::vector<ScheduledEvent> events = heap_;
    std::sort(events.begin(), events.end(),
              [](const ScheduledEvent& a, const ScheduledEvent& b) { return later(b, a); });
    return events;
}

}  // namespace leme
