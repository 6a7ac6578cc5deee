#include "models/testing/spinner.h"

#include "kernel/time_keeper.h"

namespace leme::models {

void Spinner::publish(Publisher& p) {
    p.field("Spin_P_Rate_B", rate_,
            {.unit = "rad/s", .description = "body rate, constant", .kind = FieldKind::Parameter,
             .min = -100.0, .max = 100.0});
    p.field("Spin_Y_Attitude", attitude_,
            {.description = "attitude quaternion x,y,z,w, body to reference frame",
             .kind = FieldKind::Output, .state = true});
    p.field("Spin_Y_BodyX_J", axisX_,
            {.description = "body X axis in the reference frame", .kind = FieldKind::Output});
    p.dependsOn("Spin_Y_Attitude", {"Spin_P_Rate_B"});
    p.dependsOn("Spin_Y_BodyX_J", {"Spin_Y_Attitude"});
    p.entryPoint("Step", [this] { step(); }, "propagate the attitude to the current time");
}

void Spinner::initialise() {
    lastTime_ = time().simulationTime();
    attitude_.normalize();
    axisX_ = effective(attitude_) * Eigen::Vector3d::UnitX();
}

void Spinner::step() {
    const Nanoseconds now = time().simulationTime();
    const double dt = nanosecondsToSeconds(now - lastTime_);
    lastTime_ = now;
    const double angle = rate_.norm() * dt;
    if (angle > 0.0) {
        attitude_ = attitude_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate_.normalized()));
        attitude_.normalize();
    }
    axisX_ = effective(attitude_) * Eigen::Vector3d::UnitX();
}

}  // namespace leme::models
