#pragma once
// What the scheduler panel shows, read in one go on the simulation thread: the threads, the tasks
// (where each runs, its period and phase, its processing times) and the measured totals. The GUI
// thread gets a copy and never touches the scheduler itself.

#include <QString>
#include <QStringList>
#include <cstdint>
#include <vector>

#include "kernel/scheduler.h"
#include "kernel/sim_time.h"

namespace leme {
class Simulator;
}

namespace leme::gui::scheduler {

struct TaskReading {
    QString name;
    QStringList entryPoints;
    std::size_t thread = 0;
    Nanoseconds period = -1;  // -1: not scheduled; 0: runs once
    Nanoseconds offset = 0;   // its times are offset + k * period (what reschedule takes)
    Nanoseconds next = 0;
    std::int64_t repeat = 0;
    TaskTiming timing;

    bool scheduled() const { return period >= 0; }
    // "PERIOD OFFSET" in seconds, as `reschedule TASK` takes them (the undo of a reschedule).
    QString scheduleText() const;
};

struct SchedulerReading {
    Nanoseconds simulationTime = 0;
    std::size_t threadCount = 1;
    std::vector<TaskReading> tasks;   // the scenario's order
    std::vector<TaskTiming> threads;  // busy time per instant, per thread
    TaskTiming instant;               // wall time of whole instants

    const TaskReading* task(const QString& name) const;
};

// On the simulation thread only.
SchedulerReading readScheduler(Simulator& sim);

// Seconds as the journal writes them ("0.1", "2", "0.05").
QString secondsText(Nanoseconds ns);

}  // namespace leme::gui::scheduler
