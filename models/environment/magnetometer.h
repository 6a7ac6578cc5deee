#pragma once
// MGM: a three-axis magnetometer as an interface model: the body-frame field plus a constant
// bias and white Gaussian noise from its own seeded generator, and a health flag the user can
// force false to fail the sensor.

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "kernel/model.h"

namespace leme::models {

class Magnetometer : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override;
    void restore(StateReader& reader) override;
    void step();  // entry point "Step": one measurement

  private:
    void reseedIfChanged();

    Eigen::Vector3d field_{0.0, 0.0, 0.0};     // MGM_U_Field_B, T, true field in the body frame
    Eigen::Vector3d bias_{0.0, 0.0, 0.0};      // MGM_P_Bias_B, T
    double noiseStd_ = 0.0;                    // MGM_P_NoiseStd, T, per axis (1 sigma)
    std::int64_t seed_ = 1;                    // MGM_P_Seed
    Eigen::Vector3d measured_{0.0, 0.0, 0.0};  // MGM_Y_Field_B, T
    bool valid_ = true;                        // MGM_Y_Valid
    std::mt19937_64 generator_;
    std::int64_t seededWith_ = 1;  // the seed the generator started from (a new one restarts it)
};

}  // namespace leme::models
