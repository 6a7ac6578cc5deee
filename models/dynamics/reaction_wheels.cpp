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
    const std::vector<std::string> drive = {"RW_U_TorqueCommand_B", "RW_P_MaxTorque",
                                            "RW_P_MaxSpeed", "RW_P_WheelInertia"};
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
        for (Eigen::Index axis = 0; axis < 3; ++axis) {
            const double wheelTorque = -std::clamp(torqueCommand_[axis], -maxTorque_, maxTorque_);
            double next = speed_[axis] + wheelTorque / wheelInertia_ * dt;
            // Only driving outward is stopped at the limit; a wheel set beyond it is not pulled
            // back.
            if (wheelTorque > 0.0 && next > maxSpeed_) next = std::max(speed_[axis], maxSpeed_);
            if (wheelTorque < 0.0 && next < -maxSpeed_) next = std::min(speed_[axis], -maxSpeed_);
            speed_[axis] = next;
        }
    }
    updateOutputs(dt, previousSpeed);
}

void ReactionWheels::updateOutputs(double dt, const Eigen::Vector3d& previousSpeed) {
    momentum_ = wheelInertia_ * effective(speed_);
    if (dt > 0.0) {
        reactionTorque_ = -wheelInertia_ * (speed_ - previousSpeed) / dt;
        return;
    }
    // No interval yet: report the torque the command would give now.
    for (Eigen::Index axis = 0; axis < 3; ++axis) {
        const double wheelTorque = -std::clamp(torqueCommand_[axis], -maxTorque_, maxTorque_);
        const bool atLimit =
            std::abs(speed_[axis]) >= maxSpeed_ && wheelTorque * speed_[axis] > 0.0;
        reactionTorque_[axis] = atLimit ? 0.0 : -wheelTorque;
    }
}

}  // namespace leme::models
