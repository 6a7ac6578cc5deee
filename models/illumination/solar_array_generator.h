#pragma once
// SAG: one solar array wing (thesis 6.1.3). It turns about body Y towards a commanded angle at a
// bounded rate (no actuator dynamics, as the thesis), and gives the current it generates by the
// Sun's incidence on its front face. Its geometry is published as outputs so the CSS assembly can
// link it and cast the wing's shadow on the sensors. Geometry convention: solar_panel_geometry.h.

#include <Eigen/Core>
#include <cstdint>

#include "kernel/model.h"
#include "kernel/sim_time.h"
#include "models/illumination/solar_panel_geometry.h"

namespace leme::models {

class SolarArrayGenerator : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override { writer.write(lastTime_); }
    void restore(StateReader& reader) override { reader.read(lastTime_); }
    void step();

    SolarPanelGeometry geometry() const;  // as readers see it: the effective angle

  private:
    void updateOutputs();

    // Inputs
    double commandedAngle_ = 0.0;               // SAG_U_CommandedAngle, rad
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};  // SAG_U_SunVector_B, any length
    double irradiance_ = 1361.0;                // SAG_U_Irradiance, W/m^2
    // Parameters
    double maxRate_ = 0.0174532925199433;  // SAG_P_MaxRate, rad/s (1 deg/s)
    double offset_ = 0.7;                  // SAG_P_Offset, m
    double width_ = 1.0;                   // SAG_P_Width, m
    double height_ = 1.5;                  // SAG_P_Height, m
    std::int32_t side_ = 1;                // SAG_P_Side, +1 / -1
    double efficiency_ = 0.28;             // SAG_P_Efficiency
    double packingFactor_ = 0.85;          // SAG_P_PackingFactor
    double busVoltage_ = 28.0;             // SAG_P_BusVoltage, V
    // Outputs
    double angle_ = 0.0;                     // SAG_Y_Angle, rad, state
    double current_ = 0.0;                   // SAG_Y_Current, A
    double incidence_ = 0.0;                 // SAG_Y_Incidence, rad
    Eigen::Vector3d normal_{1.0, 0.0, 0.0};  // SAG_Y_Normal_B
    double offsetOut_ = 0.7;                 // SAG_Y_Offset, m
    double widthOut_ = 1.0;                  // SAG_Y_Width, m
    double heightOut_ = 1.5;                 // SAG_Y_Height, m
    std::int32_t sideOut_ = 1;               // SAG_Y_Side

    Nanoseconds lastTime_ = 0;
};

}  // namespace leme::models
