#include "models/testing/counter.h"

namespace leme::models {

void Counter::publish(Publisher& p) {
    p.enumeration("Cnt_P_Mode", mode_,
                  {.description = "counting direction", .kind = FieldKind::Parameter,
                   .enumNames = {"Up", "Down", "Paused"}});
    p.field("Cnt_P_Increment", increment_,
            {.description = "added per step", .kind = FieldKind::Parameter, .min = 0,
             .max = 1000000});
    p.field("Cnt_Y_Count", count_,
            {.description = "steps counted", .kind = FieldKind::Output, .state = true});
    p.field("Cnt_Y_Even", even_, {.description = "count is even", .kind = FieldKind::Output});
    p.array("Cnt_P_Weights", weights_,
            {.description = "weights summed into Cnt_Y_Weighted", .kind = FieldKind::Parameter,
             .min = -10.0, .max = 10.0});
    p.field("Cnt_Y_Weighted", weightedCount_,
            {.description = "count times the sum of the weights", .kind = FieldKind::Output});
    p.dependsOn("Cnt_Y_Count", {"Cnt_P_Mode", "Cnt_P_Increment"});
    p.dependsOn("Cnt_Y_Even", {"Cnt_Y_Count"});
    p.dependsOn("Cnt_Y_Weighted", {"Cnt_Y_Count", "Cnt_P_Weights"});
    p.entryPoint("Step", [this] { step(); }, "count one step");
}

void Counter::step() {
    if (mode_ == Up) count_ += increment_;
    if (mode_ == Down) count_ -= increment_;
    // Counts on from its own memory; the derived outputs follow the count readers see.
    const std::int64_t count = effective(count_);
    even_ = count % 2 == 0;
    double sum = 0.0;
    for (double w : weights_) sum += w;
    weightedCount_ = static_cast<double>(count) * sum;
}

}  // namespace leme::models
