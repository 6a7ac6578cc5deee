#include "models/dynamics/reaction_wheels.h"

#include <algorithm>
#include <cmath>

#include "kernel/time_keeper.h"

namespace leme::models {

void ReactionWheels::publish(Publisher& p) {
    p.field("RW_P_MaxTorque", maxTorque_,
            {.unit = "N m",
             .description = "largest motor torque of each wheel",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("RW_P_MaxSpeed", maxSpeed_,
            {.unit = "rad/s",
             .description = "speed limit of each wheel (6000 rpm = 628.3 rad/s)",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("RW_P_WheelInertia", wheelInertia_,
            {.unit = "kg m^2",
             .description = "inertia of each wheel about its spin axis",
             .kind = FieldKind::Parameter,
             .min = 1e-9});
    static const char* const kAxes[3] = {"X", "Y", "Z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
        const std::string wheel = kAxes[axis];
        p.field("RW_P_Frozen" + wheel, frozen_[axis],
                {.description = "the " + wheel + " wheel holds its speed: no torque on the body",
                 .kind = FieldKind::Parameter});
        p.field("RW_P_Failed" + wheel, failed_[axis],
                {.description = "the " + wheel +
                                " wheel has seized: it stops, its momentum passes to the body",
                 .kind = FieldKind::Parameter});
    }
    p.field("RW_U_TorqueCommand_B", torqueCommand_,
            {.unit = "N m",
             .description = "torque wanted on the body about body X, Y, Z (one wheel per axis)",
             .kind = FieldKind::Input});
    p.field("RW_Y_Speed", speed_,
            {.unit = "rad/s",
             .description = "speed of the X, Y, Z wheels relative to the body",
             .kind = FieldKind::Output,
             .state = true});
    p.field("RW_Y_Momentum_B", momentum_,
            {.unit = "N m s",
             .description = "angular momentum of the wheels, body frame",
             .kind = FieldKind::Output});
    p.field("RW_Y_ReactionTorque_B", reactionTorque_,
            {.unit = "N m",
             .description = "torque the wheels apply to the body over the last step, body frame",
             .kind = FieldKind::Output});
    const std::vector<std::string> drive = {
        "RW_U_TorqueCommand_B", "RW_P_MaxTorque", "RW_P_MaxSpeed", "RW_P_WheelInertia",
        "RW_P_FrozenX",         "RW_P_FrozenY",   "RW_P_FrozenZ",  "RW_P_FailedX",
        "RW_P_FailedY",         "RW_P_FailedZ"};
    p.dependsOn("RW_Y_Speed", drive);
    // The reaction is the change of the wheels' own speed over the step, not of a forced one.
    p.dependsOn("RW_Y_ReactionTorque_B", drive);
    p.dependsOn("RW_Y_Momentum_B", {"RW_Y_Speed", "RW_P_WheelInertia"});
    p.entryPoint(
        "Step", [this] { step(); }, "drive the wheels from the last run to the current time");
}

void ReactionWheels::initialise() {
    lastTime_ = time().simulationTime();
    updateOutputs(0.0, speed_);
}

void ReactionWheels::step() {
    const Nanoseconds now = time().simulationTime();
    const double dt = nanosecondsToSeconds(now - lastTime_);
    lastTime_ = now;
    const Eigen::Vector3d previousSpeed = speed_;
    if (dt > 0.0) {
        for (Eigen::Index axis = 0; axis < 3; ++axis)
            speed_[axis] = nextSpeed(axis, speed_[axis], dt);
    }
    updateOutputs(dt, previousSpeed);
}

double ReactionWheels::nextSpeed(Eigen::Index axis, double speed, double dt) const {
    const auto wheel = static_cast<std::size_t>(axis);
    if (frozen_[wheel]) return speed;
    if (failed_[wheel]) return 0.0;
    const double wheelTorque = -std::clamp(torqueCommand_[axis], -maxTorque_, maxTorque_);
    const double next = speed + wheelTorque / wheelInertia_ * dt;
    // Only driving outward is stopped at the limit; a wheel set beyond it is not pulled back.
    if (wheelTorque > 0.0 && next > maxSpeed_) return std::max(speed, maxSpeed_);
    if (wheelTorque < 0.0 && next < -maxSpeed_) return std::min(speed, -maxSpeed_);
    return next;
}

double ReactionWheels::instantTorque(Eigen::Index axis) const {
    const auto wheel = static_cast<std::size_t>(axis);
    if (frozen_[wheel] || failed_[wheel]) return 0.0;
    const double wheelTorque = -std::clamp(torqueCommand_[axis], -maxTorque_, maxTorque_);
    const bool atLimit = std::abs(speed_[axis]) >= maxSpeed_ && wheelTorque * speed_[axis] > 0.0;
    return atLimit ? 0.0 : -wheelTorque;
}

void ReactionWheels::updateOutputs(double dt, const Eigen::Vector3d& previousSpeed) {
    momentum_ = wheelInertia_ * effective(speed_);
    if (dt > 0.0) {
        // The body gets exactly what the wheels lost, a seized wheel's whole momentum included.
        reactionTorque_ = -wheelInertia_ * (speed_ - previousSpeed) / dt;
        return;
    }
    // No interval yet: report the torque the command would give now.
    for (Eigen::Index axis = 0; axis < 3; ++axis) reactionTorque_[axis] = instantTorque(axis);
}

}  // namespace leme::models
