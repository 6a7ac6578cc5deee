#pragma once
// SunIrradiance: the solar irradiance reaching the spacecraft, the solar constant at 1 AU
// scaled by the inverse square of the distance, reduced by the Earth's shadow.

#include <Eigen/Core>

#include "kernel/model.h"
#include "models/environment/astro_constants.h"

namespace leme::models {

class SunIrradiance : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override { step(); }
    void step();  // entry point "Step"

  private:
    Eigen::Vector3d sunPosition_{kAstronomicalUnit, 0.0, 0.0};  // SunIrr_U_SunPosition_J, m
    Eigen::Vector3d position_{0.0, 0.0, 0.0};                   // SunIrr_U_Position_J, m
    bool eclipse_ = false;                                      // SunIrr_U_Eclipse
    double shadowFraction_ = 0.0;                               // SunIrr_U_ShadowFraction
    double solarConstant_ = 1361.0;  // SunIrr_P_SolarConstant, W/m2 at 1 AU (Kopp & Lean 2011)
    double irradiance_ = 0.0;        // SunIrr_Y_Irradiance, W/m2
};

}  // namespace leme::models
