#pragma once
// SunDet: the on-board Sun determination (thesis 6.1.4, Fig 6.5) wrapping the flight core's
// least squares over the lit coarse Sun sensors (flight/sun_determination.h).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "kernel/model.h"
#include "models/obc/flight/sun_determination.h"

namespace leme::models {

class SunDet : public Model {
  public:
    static constexpr std::size_t kSensorCount = SUN_DET_SENSOR_COUNT;

    explicit SunDet(std::string name);

    void publish(Publisher& publisher) override;
    void step();  // entry point "Step"

  private:
    // Inputs
    std::array<double, kSensorCount> currents_{};  // SunDet_U_Currents, mA
    // Parameters
    std::array<double, 3 * kSensorCount> boresights_{};  // SunDet_P_Boresights_B
    double maxCurrent_ = 1.0;                            // SunDet_P_MaxCurrent, mA
    double currentThreshold_ = 1e-3;                     // SunDet_P_CurrentThreshold, mA
    double minElevation_ = 0.0;                          // SunDet_P_MinElevation, rad
    // Outputs
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};  // SunDet_Y_SunVector_B, state (kept when dark)
    bool valid_ = false;                        // SunDet_Y_Valid
    std::int32_t sensorsUsed_ = 0;              // SunDet_Y_SensorsUsed
};

}  // namespace leme::models
