#include "app/gui/scheduler/scheduler_reading.h"

#include <map>

#include "kernel/entry_point.h"
#include "kernel/simulator.h"

namespace leme::gui::scheduler {

QString secondsText(Nanoseconds ns) { return QString::fromStdString(formatSeconds(ns)); }

QString TaskReading::scheduleText() const {
    return secondsText(period) + QLatin1Char(' ') + secondsText(offset);
}

const TaskReading* SchedulerReading::task(const QString& name) const {
    for (const TaskReading& t : tasks) {
        if (t.name == name) return &t;
    }
    return nullptr;
}

SchedulerReading readScheduler(Simulator& sim) {
    const Scheduler& scheduler = sim.scheduler();
    SchedulerReading reading;
    reading.simulationTime = sim.simulationTime();
    reading.threadCount = scheduler.threadCount();
    reading.threads = scheduler.threadTiming();
    reading.instant = scheduler.instantTiming();
    std::map<const Task*, ScheduledEvent> events;
    for (const ScheduledEvent& e : scheduler.pending()) events.emplace(e.task, e);
    for (const auto& task : scheduler.tasks()) {
        TaskReading t;
        t.name = QString::fromStdString(task->name);
        for (const EntryPoint* e : task->entryPoints) {
            if (e) t.entryPoints << QString::fromStdString(e->path);
        }
        t.thread = task->thread;
        t.timing = task->timing;
        if (auto it = events.find(task.get()); it != events.end()) {
            t.period = it->second.period;
            t.next = it->second.nextTime;
            t.repeat = it->second.repeat;
            // The phase of the next run on the period's grid: rescheduling to (period, offset)
            // puts the task back on the times it had.
            t.offset = t.period > 0 ? t.next % t.period : 0;
        }
        reading.tasks.push_back(std::move(t));
    }
    return reading;
}

}  // namespace leme::gui::scheduler
