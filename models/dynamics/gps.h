#pragma once
// GPS receiver: the position and velocity from SCDynamics plus a fixed position bias and seeded
// Gaussian noise per J2000 axis. GPS_Y_Valid is true; a user forces it false to inject a failure.

#include <Eigen/Core>
#include <cstdint>

#include "kernel/model.h"
#include "models/dynamics/gaussian_noise.h"

namespace leme::models {

class Gps : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override { noise_.store(writer); }
    void restore(StateReader& reader) override { noise_.restore(reader); }
    void step();  // entry point "Step": takes a fix

  private:
    Eigen::Vector3d truePosition_{0.0, 0.0, 0.0};  // m, J2000
    Eigen::Vector3d trueVelocity_{0.0, 0.0, 0.0};  // m/s, J2000
    Eigen::Vector3d positionBias_{0.0, 0.0, 0.0};  // m, J2000
    double positionSigma_ = 5.0;                   // m per axis
    double velocitySigma_ = 0.05;                  // m/s per axis
    std::int64_t seed_ = 3;
    Eigen::Vector3d measuredPosition_{0.0, 0.0, 0.0};
    Eigen::Vector3d measuredVelocity_{0.0, 0.0, 0.0};
    bool valid_ = true;
    GaussianNoise noise_;
};

}  // namespace leme::models
