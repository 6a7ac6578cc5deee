#pragma once
// CSS: one coarse Sun sensor, a photocell whose current follows the cosine of the Sun's incidence
// on its plane (thesis 6.1.2). Current = I_max * (cos(incidence) * E_sun + max(0, n . A)) / E_ref,
// saturating at I_max, where A is the albedo vector in the body frame (W/m^2; a plate of normal n
// that sees the whole lit Earth receives n . A). The direct Sun counts only inside the field of
// view and when it is not behind a fixed azimuth/elevation mask or a solar panel.
//
// Sensor frame: boresight b = CSS_P_Boresight_B, azimuth 0 along the part of
// CSS_P_AzimuthReference_B perpendicular to b, azimuth 90 deg along b x reference; elevation is
// measured from the sensor plane (90 deg on the boresight).

#include <Eigen/Core>
#include <array>

#include "kernel/model.h"

namespace leme::models {

class CoarseSunSensor : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void configure() override;
    void step();

    // Used by the assembly (which owns the sensor) to place it and cast the panels' shadows.
    const Eigen::Vector3d& position() const { return position_; }
    const Eigen::Vector3d& boresight() const { return boresight_; }
    void setMounting(const Eigen::Vector3d& position, const Eigen::Vector3d& boresight,
                     const Eigen::Vector3d& azimuthReference);
    bool failed() const { return failed_; }
    double current() const { return current_; }

  private:
    bool insideMask(const std::array<double, 4>& mask, double azimuth, double elevation) const;

    // Inputs
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};  // CSS_U_SunVector_B, any length
    double irradiance_ = 1361.0;                // CSS_U_Irradiance, W/m^2
    Eigen::Vector3d albedo_{0.0, 0.0, 0.0};     // CSS_U_Albedo_B, W/m^2
    double albedoIrradiance_ = 0.0;             // CSS_U_AlbedoIrradiance, W/m^2
    bool panelShadow_ = false;                  // CSS_U_PanelShadow
    // Parameters
    Eigen::Vector3d position_{0.5, 0.5, 0.5};          // CSS_P_Position_B, m
    Eigen::Vector3d boresight_{1.0, 0.0, 0.0};         // CSS_P_Boresight_B
    Eigen::Vector3d azimuthReference_{0.0, 0.0, 1.0};  // CSS_P_AzimuthReference_B
    double halfAngle_ = 1.5707963267948966;            // CSS_P_HalfAngle, rad
    double maxCurrent_ = 1.0;                          // CSS_P_MaxCurrent, mA
    double referenceIrradiance_ = 1361.0;              // CSS_P_ReferenceIrradiance, W/m^2
    // Masks: {azimuth min, azimuth max, elevation min, elevation max}, rad; an azimuth range
    // with min > max wraps through 180 deg.
    std::array<double, 4> mask1_{0.0, 0.0, 0.0, 0.0};  // CSS_P_Mask1
    std::array<double, 4> mask2_{0.0, 0.0, 0.0, 0.0};  // CSS_P_Mask2
    bool mask1Enabled_ = false;                        // CSS_P_Mask1Enabled
    bool mask2Enabled_ = false;                        // CSS_P_Mask2Enabled
    bool failed_ = false;                              // CSS_P_Failed
    // Outputs
    double current_ = 0.0;        // CSS_Y_Current, mA
    double albedoCurrent_ = 0.0;  // CSS_Y_AlbedoCurrent, mA
    double incidence_ = 0.0;      // CSS_Y_Incidence, rad
    bool shadow_ = false;         // CSS_Y_Shadow
};

}  // namespace leme::models
