#include "models/illumination/coarse_sun_sensor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

namespace leme::models {

void CoarseSunSensor::publish(Publisher& p) {
    p.field("CSS_U_SunVector_B", sunVector_,
            {.description = "direction to the Sun in the body frame, any length",
             .kind = FieldKind::Input});
    p.field("CSS_U_Irradiance", irradiance_,
            {.unit = "W/m^2",
             .description = "solar irradiance at the spacecraft (0 in eclipse)",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.field("CSS_U_Albedo_B", albedo_,
            {.unit = "W/m^2",
             .description = "albedo vector, body frame: a plate of normal n receives n . A",
             .kind = FieldKind::Input});
    p.field("CSS_U_AlbedoIrradiance", albedoIrradiance_,
            {.unit = "W/m^2",
             .description = "albedo on the sensor's plane from the Earth cells in front of it "
                            "(Albedo.Albedo_Y_SensorIrradiance); adds to n . A",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.field("CSS_U_PanelShadow", panelShadow_,
            {.description = "a solar panel is between the sensor and the Sun",
             .kind = FieldKind::Input});
    p.field(
        "CSS_P_Position_B", position_,
        {.unit = "m", .description = "sensor position, body frame", .kind = FieldKind::Parameter});
    p.field("CSS_P_Boresight_B", boresight_,
            {.description = "normal of the sensor plane, body frame (normalised at use)",
             .kind = FieldKind::Parameter});
    p.field("CSS_P_AzimuthReference_B", azimuthReference_,
            {.description = "direction of azimuth 0 (its part perpendicular to the boresight)",
             .kind = FieldKind::Parameter});
    p.field("CSS_P_HalfAngle", halfAngle_,
            {.unit = "rad",
             .description = "field of view half-angle about the boresight",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = std::numbers::pi / 2});
    p.field("CSS_P_MaxCurrent", maxCurrent_,
            {.unit = "mA",
             .description = "current at normal incidence and the reference irradiance",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("CSS_P_ReferenceIrradiance", referenceIrradiance_,
            {.unit = "W/m^2",
             .description = "irradiance that gives the maximum current",
             .kind = FieldKind::Parameter,
             .min = 1e-3});
    p.array("CSS_P_Mask1", std::span<double>(mask1_),
            {.unit = "rad",
             .description = "fixed shadow mask: azimuth min, max, elevation min, max",
             .kind = FieldKind::Parameter,
             .min = -std::numbers::pi,
             .max = std::numbers::pi});
    p.field("CSS_P_Mask1Enabled", mask1Enabled_,
            {.description = "mask 1 blocks the Sun", .kind = FieldKind::Parameter});
    p.array("CSS_P_Mask2", std::span<double>(mask2_),
            {.unit = "rad",
             .description = "fixed shadow mask: azimuth min, max, elevation min, max",
             .kind = FieldKind::Parameter,
             .min = -std::numbers::pi,
             .max = std::numbers::pi});
    p.field("CSS_P_Mask2Enabled", mask2Enabled_,
            {.description = "mask 2 blocks the Sun", .kind = FieldKind::Parameter});
    p.field("CSS_P_Failed", failed_,
            {.description = "failed sensor: no current", .kind = FieldKind::Parameter});
    p.field("CSS_Y_Current", current_,
            {.unit = "mA",
             .description = "output current, 0 to CSS_P_MaxCurrent",
             .kind = FieldKind::Output});
    p.field("CSS_Y_AlbedoCurrent", albedoCurrent_,
            {.unit = "mA",
             .description = "part of the current due to the albedo",
             .kind = FieldKind::Output});
    p.field("CSS_Y_Incidence", incidence_,
            {.unit = "rad",
             .description = "angle between the boresight and the Sun",
             .kind = FieldKind::Output});
    p.field("CSS_Y_Shadow", shadow_,
            {.description = "the Sun is in the field of view but hidden by a mask or a panel",
             .kind = FieldKind::Output});
    // Each output from the inputs and parameters; none from another output.
    const std::vector<std::string> pointing = {"CSS_U_SunVector_B", "CSS_P_Boresight_B"};
    std::vector<std::string> shadow = pointing;
    shadow.insert(shadow.end(),
                  {"CSS_U_PanelShadow", "CSS_P_AzimuthReference_B", "CSS_P_HalfAngle",
                   "CSS_P_Mask1", "CSS_P_Mask1Enabled", "CSS_P_Mask2", "CSS_P_Mask2Enabled"});
    const std::vector<std::string> scale = {"CSS_P_MaxCurrent", "CSS_P_ReferenceIrradiance",
                                            "CSS_P_Failed"};
    std::vector<std::string> albedo = {"CSS_U_Albedo_B", "CSS_U_AlbedoIrradiance",
                                       "CSS_P_Boresight_B"};
    albedo.insert(albedo.end(), scale.begin(), scale.end());
    std::vector<std::string> current = shadow;
    current.insert(current.end(), {"CSS_U_Irradiance", "CSS_U_Albedo_B", "CSS_U_AlbedoIrradiance"});
    current.insert(current.end(), scale.begin(), scale.end());
    p.dependsOn("CSS_Y_Incidence", pointing);
    p.dependsOn("CSS_Y_Shadow", shadow);
    p.dependsOn("CSS_Y_Current", current);
    p.dependsOn("CSS_Y_AlbedoCurrent", albedo);
    p.entryPoint(
        "Step", [this] { step(); }, "compute the current");
}

void CoarseSunSensor::configure() {
    if (boresight_.norm() == 0.0) {
        throw std::invalid_argument(path() + ".CSS_P_Boresight_B: zero vector");
    }
}

void CoarseSunSensor::setMounting(const Eigen::Vector3d& position, const Eigen::Vector3d& boresight,
                                  const Eigen::Vector3d& azimuthReference) {
    position_ = position;
    boresight_ = boresight;
    azimuthReference_ = azimuthReference;
}

bool CoarseSunSensor::insideMask(const std::array<double, 4>& mask, double azimuth,
                                 double elevation) const {
    const bool inElevation = elevation >= mask[2] && elevation <= mask[3];
    const bool inAzimuth = mask[0] <= mask[1] ? (azimuth >= mask[0] && azimuth <= mask[1])
                                              : (azimuth >= mask[0] || azimuth <= mask[1]);
    return inElevation && inAzimuth;
}

void CoarseSunSensor::step() {
    const double boresightLength = boresight_.norm();
    const Eigen::Vector3d b =
        boresightLength > 0.0 ? Eigen::Vector3d(boresight_ / boresightLength) : boresight_;
    const double sunLength = sunVector_.norm();
    double direct = 0.0;
    shadow_ = false;
    incidence_ = std::numbers::pi;
    if (sunLength > 0.0 && boresightLength > 0.0) {
        const Eigen::Vector3d sun = sunVector_ / sunLength;
        const double cosIncidence = std::clamp(b.dot(sun), -1.0, 1.0);
        const double incidence = std::acos(cosIncidence);
        incidence_ = incidence;  // published; the current follows the geometry, not the output
        if (cosIncidence > 0.0 && incidence <= halfAngle_) {
            // Azimuth and elevation of the Sun in the sensor frame, for the fixed masks.
            Eigen::Vector3d x = azimuthReference_ - azimuthReference_.dot(b) * b;
            if (x.norm() < 1e-9) x = b.unitOrthogonal();
            x.normalize();
            const Eigen::Vector3d y = b.cross(x);
            const double azimuth = std::atan2(y.dot(sun), x.dot(sun));
            const double elevation = std::numbers::pi / 2 - incidence;
            const bool masked = (mask1Enabled_ && insideMask(mask1_, azimuth, elevation)) ||
                                (mask2Enabled_ && insideMask(mask2_, azimuth, elevation));
            shadow_ = masked || panelShadow_;
            if (!shadow_) direct = cosIncidence * irradiance_;
        }
    }
    const double reflected =
        albedoIrradiance_ + (boresightLength > 0.0 ? std::max(0.0, b.dot(albedo_)) : 0.0);
    const double scale = maxCurrent_ / referenceIrradiance_;
    if (failed_) {
        current_ = 0.0;
        albedoCurrent_ = 0.0;
        return;
    }
    current_ = std::min(maxCurrent_, scale * (direct + reflected));
    // The albedo's share saturates as the current does (min(current, scale * reflected) with
    // direct >= 0), written from the inputs so a forced current does not move it.
    albedoCurrent_ = std::min(maxCurrent_, scale * reflected);
}

}  // namespace leme::models
