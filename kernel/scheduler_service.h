#pragma once
// The Scheduler service (thesis 6.13, Figs 6.61-6.62): the scheduler's measurements as fields, so
// they can be plotted, recorded and used in breakpoints like any other. Per task, per thread and
// per instant: the wall-clock processing time of the last run, the mean and the maximum, in
// seconds; and where each task runs. Times are measured only while Sched_P_Measure is true:
// they differ from run to run, and nothing in the simulation reads them.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/model.h"
#include "kernel/scheduler.h"

namespace leme {

class SchedulerService : public Model {
  public:
    static constexpr const char* kName = "Scheduler";
    // One set of task fields per name (the scenario's tasks, known before they are made).
    SchedulerService(const Scheduler& scheduler, std::vector<std::string> taskNames);

    void publish(Publisher& publisher) override;
    // After each instant: copies what the scheduler measured into the fields.
    void refresh();

  private:
    struct TaskFields {
        double last = 0.0, mean = 0.0, max = 0.0;
        std::int32_t thread = 0;
    };
    using PerThread = std::array<double, Scheduler::kMaxThreads>;

    const Scheduler& scheduler_;
    bool measure_ = false;  // Sched_P_Measure
    std::int32_t threadCount_ = 1;
    double cycleLast_ = 0.0, cycleMean_ = 0.0, cycleMax_ = 0.0;
    PerThread threadLast_{}, threadMean_{}, threadMax_{};
    std::vector<std::string> taskNames_;
    std::vector<TaskFields> tasks_;   // one per name, sized before Publish
    std::vector<const Task*> found_;  // the scheduler's task of each name, once made
};

}  // namespace leme
