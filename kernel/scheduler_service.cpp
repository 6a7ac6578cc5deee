#include "kernel/scheduler_service.h"

namespace leme {

namespace {
constexpr double kSecondsPerNs = 1e-9;
}

SchedulerService::SchedulerService(const Scheduler& scheduler, std::vector<std::string> taskNames)
    : Model(kName),
      scheduler_(scheduler),
      taskNames_(std::move(taskNames)),
      tasks_(taskNames_.size()) {}

void SchedulerService::publish(Publisher& p) {
    p.field("Sched_P_Measure", measure_,
            {.description = "publish the processing times below (wall clock: they differ from "
                            "run to run; the simulation never reads them)",
             .kind = FieldKind::Parameter});
    p.field("Sched_Y_ThreadCount", threadCount_,
            {.description = "threads the tasks run on (thread 0 is the simulation thread)",
             .kind = FieldKind::Output});
    const FieldMeta seconds{.unit = "s", .kind = FieldKind::Output};
    auto timed = [&](const std::string& name, double& value, const std::string& what) {
        FieldMeta meta = seconds;
        meta.description = what;
        p.field(name, value, meta);
    };
    timed("Sched_Y_CycleTime", cycleLast_, "wall time of the last instant, every thread's work");
    timed("Sched_Y_CycleTimeMean", cycleMean_, "mean wall time of an instant");
    timed("Sched_Y_CycleTimeMax", cycleMax_, "longest wall time of an instant");
    auto perThread = [&](const std::string& name, PerThread& values, const std::string& what) {
        FieldMeta meta = seconds;
        meta.description = what + " (thread 0, 1, ...)";
        p.array(name, std::span<double>(values), meta);
    };
    perThread("Sched_Y_ThreadTime", threadLast_, "each thread's busy time in the last instant");
    perThread("Sched_Y_ThreadTimeMean", threadMean_, "each thread's mean busy time per instant");
    perThread("Sched_Y_ThreadTimeMax", threadMax_, "each thread's longest busy time in an instant");
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
        const std::string& name = taskNames_[i];
        const std::string prefix = "Sched_Y_" + name;
        TaskFields& t = tasks_[i];
        timed(prefix + "_Time", t.last, "task " + name + ": its last run's time");
        timed(prefix + "_TimeMean", t.mean, "task " + name + ": mean time of a run");
        timed(prefix + "_TimeMax", t.max, "task " + name + ": longest run");
        p.field(
            prefix + "_Thread", t.thread,
            {.description = "task " + name + ": the thread it runs on", .kind = FieldKind::Output});
    }
}

void SchedulerService::refresh() {
    threadCount_ = static_cast<std::int32_t>(scheduler_.threadCount());
    if (found_.size() != taskNames_.size()) {
        found_.assign(taskNames_.size(), nullptr);
        for (std::size_t i = 0; i < taskNames_.size(); ++i) {
            for (const auto& task : scheduler_.tasks()) {
                if (task->name == taskNames_[i]) found_[i] = task.get();
            }
        }
    }
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
        if (found_[i]) tasks_[i].thread = static_cast<std::int32_t>(found_[i]->thread);
    }
    if (!measure_) return;
    auto seconds = [](double ns) { return ns * kSecondsPerNs; };
    const TaskTiming& cycle = scheduler_.instantTiming();
    cycleLast_ = seconds(static_cast<double>(cycle.lastNs));
    cycleMean_ = seconds(cycle.meanNs());
    cycleMax_ = seconds(static_cast<double>(cycle.maxNs));
    const auto& threads = scheduler_.threadTiming();
    for (std::size_t k = 0; k < threadLast_.size(); ++k) {
        const TaskTiming none;
        const TaskTiming& t = k < threads.size() ? threads[k] : none;
        threadLast_[k] = seconds(static_cast<double>(t.lastNs));
        threadMean_[k] = seconds(t.meanNs());
        threadMax_[k] = seconds(static_cast<double>(t.maxNs));
    }
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
        if (!found_[i]) continue;
        const TaskTiming& t = found_[i]->timing;
        tasks_[i].last = seconds(static_cast<double>(t.lastNs));
        tasks_[i].mean = seconds(t.meanNs());
        tasks_[i].max = seconds(static_cast<double>(t.maxNs));
    }
}

}  // namespace leme
