#pragma once
// CSSAsbShadow: the eight coarse Sun sensors on the two-cube body, with the shadows the two solar
// array wings cast on them (thesis 6.1.2, Fig 6.3). It owns the children CSS1..CSS8, feeds them
// its Sun, irradiance and albedo inputs, and decides for each whether a wing lies on the ray from
// the sensor to the Sun.
//
// Body (frame B, origin at the platform centre): platform cube 1 m a side, [-0.5, 0.5]^3; payload
// cube 0.6 m a side on the +Z face, [-0.3, 0.3]^2 x [0.5, 1.1]. The sensors sit on the platform's
// eight vertices, boresights along the outward body diagonals (+-1, +-1, +-1)/sqrt(3):
//   CSS1 (+X+Y+Z)  CSS2 (+X+Y-Z)  CSS3 (+X-Y+Z)  CSS4 (+X-Y-Z)
//   CSS5 (-X+Y+Z)  CSS6 (-X+Y-Z)  CSS7 (-X-Y+Z)  CSS8 (-X-Y-Z)
// Their azimuth 0 points along the projection of body +Z (-Z for the -Z sensors). The wings'
// geometry comes in through the SAG inputs (SAG1 normally on +Y, SAG2 on -Y).
// The albedo reaches each sensor from the Earth cells in front of its plane: the Albedo model
// sums them per sensor (Albedo_Y_SensorIrradiance, from the boresights this assembly publishes)
// into CSS_U_SensorAlbedo. The vector input CSS_U_Albedo_B adds n . A on top (the baseline
// links the user's injection there, thesis Albedo_J2BF), so no model reads another's memory.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "kernel/field_link.h"
#include "kernel/model.h"
#include "models/illumination/solar_panel_geometry.h"

namespace leme::models {

class CoarseSunSensor;

class CssAssemblyShadow : public Model {
  public:
    static constexpr std::size_t kSensorCount = 8;
    static constexpr double kPlatformSide = 1.0;  // m
    static constexpr double kPayloadSide = 0.6;   // m

    explicit CssAssemblyShadow(std::string name);

    void publish(Publisher& publisher) override;
    void connect() override;
    void step();

    CoarseSunSensor& sensor(std::size_t index) const { return *sensors_[index]; }

  private:
    struct WingInputs {
        double angle = 0.0;
        double offset = 0.7;
        double width = 1.0;
        double height = 1.5;
        std::int32_t side = 1;
        SolarPanelGeometry geometry() const;
    };
    void publishWing(Publisher& p, const std::string& prefix, WingInputs& wing);

    std::array<CoarseSunSensor*, kSensorCount> sensors_{};
    // Inputs
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};           // CSS_U_SunVector_B
    double irradiance_ = 1361.0;                         // CSS_U_Irradiance, W/m^2
    Eigen::Vector3d albedo_{0.0, 0.0, 0.0};              // CSS_U_Albedo_B, W/m^2
    std::array<double, kSensorCount> sensorAlbedo_{};    // CSS_U_SensorAlbedo, W/m^2
    std::array<double, 3 * kSensorCount> boresights_{};  // CSS_Y_Boresights_B
    WingInputs wing1_{.side = 1};                        // CSS_U_SAG1*
    WingInputs wing2_{.side = -1};                       // CSS_U_SAG2*
    // Parameters
    bool panelShadows_ = true;  // CSS_P_PanelShadows
    // Outputs
    bool valid_ = true;                            // CSS_Y_Valid
    std::array<double, kSensorCount> currents_{};  // CSS_Y_Currents, mA
    // Internal wiring into each child, as kernel links would do it, so forcings still apply.
    std::array<std::array<FieldLink, 3>, kSensorCount> intoSensor_{};
    std::array<Field*, kSensorCount> panelShadowInput_{};
    std::array<Field*, kSensorCount> albedoInput_{};
    std::array<const Field*, kSensorCount> currentOutput_{};
};

}  // namespace leme::models
