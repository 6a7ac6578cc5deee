#pragma once
// Three orthogonal reaction wheels along body X, Y and Z (thesis 6.9). The command is the torque
// wanted on the body; each wheel's motor applies the opposite torque to the wheel, limited to
// RW_P_MaxTorque, and a wheel at its speed limit cannot be driven faster, so its torque drops to
// what keeps it at the limit (zero). The torque reported on the body is the wheel's momentum
// change over the step, so body and wheels exchange momentum exactly.
//
// Time: Step brings the wheel speeds from the time it last ran to the current time, with the
// command read at this Step held over that interval (as SCDynamics holds its torque input).
// The wheel speed is relative to the body; the body rate's share of the wheel momentum is
// neglected (it is far below the wheel speeds).
//
// Faults, per wheel (thesis 6.9, Table 6.7 node 0.2.1.1.2 freezes the X wheel): a frozen wheel
// keeps its speed whatever it is commanded, so it gives the body no torque; a failed wheel has
// seized: it stops within the step, its momentum passes to the body, and it then stays at rest.
// (A wheel whose motor just stops would coast at its speed with no torque, which without bearing
// friction is what frozen does.) Frozen wins over failed. Setting RW_Y_Speed puts momentum into a
// wheel from outside (the thesis's "RWx = -5000 RPM"); it is not exchanged with the body.

#include <Eigen/Core>
#include <array>
#include <numbers>

#include "kernel/model.h"
#include "kernel/sim_time.h"

namespace leme::models {

class ReactionWheels : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override { writer.write(lastTime_); }
    void restore(StateReader& reader) override { reader.read(lastTime_); }
    void step();  // entry point "Step"

  private:
    void updateOutputs(double dt, const Eigen::Vector3d& previousSpeed);
    // The speed the wheel on `axis` has after dt seconds from `speed`, by its command and faults.
    double nextSpeed(Eigen::Index axis, double speed, double dt) const;
    // The torque the wheel on `axis` would give the body now (no interval yet).
    double instantTorque(Eigen::Index axis) const;

    double maxTorque_ = 0.5;                                    // N m, per wheel
    double maxSpeed_ = 6000.0 * 2.0 * std::numbers::pi / 60.0;  // rad/s (6000 rpm)
    double wheelInertia_ = 0.02;                       // kg m^2, each wheel about its spin axis
    std::array<bool, 3> frozen_{false, false, false};  // X, Y, Z wheel holds its speed
    std::array<bool, 3> failed_{false, false, false};  // X, Y, Z wheel has seized
    Eigen::Vector3d torqueCommand_{0.0, 0.0, 0.0};     // N m, wanted on the body, body frame
    Eigen::Vector3d speed_{0.0, 0.0, 0.0};             // rad/s, each wheel relative to the body
    Eigen::Vector3d momentum_{0.0, 0.0, 0.0};          // N m s, body frame
    Eigen::Vector3d reactionTorque_{0.0, 0.0, 0.0};    // N m, on the body, body frame
    Nanoseconds lastTime_ = 0;
};

}  // namespace leme::models
