#pragma once
// A body spinning at a constant body rate: the attitude quaternion is propagated exactly,
// q(t + dt) = q(t) * exp(omega dt / 2), so tests can compare with the closed-form rotation.

#include <Eigen/Geometry>

#include "kernel/model.h"
#include "kernel/sim_time.h"

namespace leme::models {

class Spinner : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override { writer.write(lastTime_); }
    void restore(StateReader& reader) override { reader.read(lastTime_); }
    void step();

  private:
    Eigen::Vector3d rate_{0.0, 0.0, 0.0};                          // Spin_P_Rate_B, rad/s
    Eigen::Quaterniond attitude_{Eigen::Quaterniond::Identity()};  // Spin_Y_Attitude (J2000->B)
    Eigen::Vector3d axisX_{1.0, 0.0, 0.0};                         // Spin_Y_BodyX_J
    Nanoseconds lastTime_ = 0;
};

}  // namespace leme::models
