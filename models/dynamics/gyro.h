#pragma once
// Rate gyro: the body rate from SCDynamics plus a constant bias and seeded white Gaussian noise
// (one draw per axis per Step). Gyro_Y_Valid is true; a user forces it false to inject a failure.

#include <Eigen/Core>
#include <cstdint>

#include "kernel/model.h"
#include "models/dynamics/gaussian_noise.h"

namespace leme::models {

class Gyro : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override { noise_.store(writer); }
    void restore(StateReader& reader) override { noise_.restore(reader); }
    void step();  // entry point "Step": takes a measurement

  private:
    Eigen::Vector3d trueRate_{0.0, 0.0, 0.0};  // rad/s, body
    Eigen::Vector3d bias_{0.0, 0.0, 0.0};      // rad/s, body
    double noiseSigma_ = 1e-5;                 // rad/s, per axis and sample
    std::int64_t seed_ = 1;
    Eigen::Vector3d measuredRate_{0.0, 0.0, 0.0};  // rad/s, body
    bool valid_ = true;
    GaussianNoise noise_;
};

}  // namespace leme::models
