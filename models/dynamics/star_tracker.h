#pragma once
// Star tracker (STR): the attitude quaternion from SCDynamics turned by a small rotation, a fixed
// misalignment plus seeded Gaussian noise per body axis: q_measured = q_true (x) exp(dtheta / 2),
// dtheta in the body frame. STR_Y_Valid is true; a user forces it false to inject a failure.

#include <Eigen/Geometry>
#include <cstdint>

#include "kernel/model.h"
#include "models/dynamics/gaussian_noise.h"

namespace leme::models {

class StarTracker : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override { noise_.store(writer); }
    void restore(StateReader& reader) override { noise_.restore(reader); }
    void step();  // entry point "Step": takes a measurement

  private:
    void measure(const Eigen::Vector3d& error);

    Eigen::Quaterniond trueAttitude_{Eigen::Quaterniond::Identity()};  // body relative to J2000
    Eigen::Vector3d misalignment_{0.0, 0.0, 0.0};                      // rad, rotation vector
    double noiseSigma_ = 5e-5;                                         // rad per axis (~10")
    std::int64_t seed_ = 2;
    Eigen::Quaterniond measuredAttitude_{Eigen::Quaterniond::Identity()};
    bool valid_ = true;
    GaussianNoise noise_;
};

}  // namespace leme::models
