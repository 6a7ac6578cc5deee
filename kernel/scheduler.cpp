#include "kernel/scheduler.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "kernel/model.h"

namespace leme {

namespace {
// std heap functions build a max-heap: "later" events compare as smaller priority.
bool later(const ScheduledEvent& a, const ScheduledEvent& b) {
    return a.nextTime != b.nextTime ? a.nextTime > b.nextTime : a.id > b.id;
}
}  // namespace

Task& Scheduler::addTask(std::string name, std::vector<EntryPoint*> entryPoints) {
    tasks_.push_back(std::make_unique<Task>(Task{std::move(name), std::move(entryPoints), {}}));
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
    entryPoint.owner->prepareInputs();
    entryPoint.body();
    ++entryPoint.runs;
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
    std::size_t count = 0;
    using Clock = std::chrono::steady_clock;
    for (const ScheduledEvent& event : dueNow_) {
        const Clock::time_point started = Clock::now();
        for (EntryPoint* ep : event.task->entryPoints) {
            try {
                dispatch(*ep);
            } catch (const std::exception& e) {
                dispatches_ += count;
                throw std::runtime_error(ep->path + ": " + e.what());
            }
            ++count;
        }
        TaskTiming& timing = event.task->timing;
        timing.lastNs =
            std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - started).count();
        timing.maxNs = std::max(timing.maxNs, timing.lastNs);
        timing.totalNs += timing.lastNs;
        ++timing.runs;
    }
    dispatches_ += count;
    return count;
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
