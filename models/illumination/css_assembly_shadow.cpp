#include "models/illumination/css_assembly_shadow.h"

#include <cmath>
#include <cstring>
#include <span>
#include <stdexcept>

#include "models/illumination/coarse_sun_sensor.h"

namespace leme::models {

namespace {

// Vertex signs of CSS1..CSS8 (see the header).
constexpr std::array<std::array<double, 3>, CssAssemblyShadow::kSensorCount> kVertexSigns{{
    {1, 1, 1},
    {1, 1, -1},
    {1, -1, 1},
    {1, -1, -1},
    {-1, 1, 1},
    {-1, 1, -1},
    {-1, -1, 1},
    {-1, -1, -1},
}};
}  // namespace

CssAssemblyShadow::CssAssemblyShadow(std::string name) : Model(std::move(name)) {
    const double half = 0.5 * kPlatformSide;
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        auto sensor = std::make_unique<CoarseSunSensor>("CSS" + std::to_string(i + 1));
        const Eigen::Vector3d signs(kVertexSigns[i][0], kVertexSigns[i][1], kVertexSigns[i][2]);
        sensor->setMounting(half * signs, signs.normalized(), Eigen::Vector3d(0.0, 0.0, signs.z()));
        sensors_[i] = static_cast<CoarseSunSensor*>(&addChild(std::move(sensor)));
    }
}

SolarPanelGeometry CssAssemblyShadow::WingInputs::geometry() const {
    return {.angle = angle,
            .offset = offset,
            .width = width,
            .height = height,
            .side = side < 0 ? -1 : 1};
}

void CssAssemblyShadow::publishWing(Publisher& p, const std::string& prefix, WingInputs& wing) {
    p.field("CSS_U_" + prefix + "Angle", wing.angle,
            {.unit = "rad",
             .description = prefix + " wing angle about body +Y (SAG_Y_Angle)",
             .kind = FieldKind::Input});
    p.field("CSS_U_" + prefix + "Offset", wing.offset,
            {.unit = "m",
             .description = prefix + " body centre to inner edge (SAG_Y_Offset)",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.field("CSS_U_" + prefix + "Width", wing.width,
            {.unit = "m",
             .description = prefix + " extent along Y (SAG_Y_Width)",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.field("CSS_U_" + prefix + "Height", wing.height,
            {.unit = "m",
             .description = prefix + " extent across Y (SAG_Y_Height)",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.field("CSS_U_" + prefix + "Side", wing.side,
            {.description = prefix + " side, +1: +Y, -1: -Y (SAG_Y_Side)",
             .kind = FieldKind::Input,
             .min = -1,
             .max = 1});
}

void CssAssemblyShadow::publish(Publisher& p) {
    p.field("CSS_U_SunVector_B", sunVector_,
            {.description = "direction to the Sun in the body frame (Sun_J2BF), any length",
             .kind = FieldKind::Input});
    p.field("CSS_U_Irradiance", irradiance_,
            {.unit = "W/m^2",
             .description = "solar irradiance at the spacecraft (0 in eclipse)",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.field("CSS_U_Albedo_B", albedo_,
            {.unit = "W/m^2",
             .description = "albedo vector, body frame (Albedo_J2BF): a plate of normal n "
                            "receives n . A",
             .kind = FieldKind::Input});
    p.array("CSS_U_SensorAlbedo", std::span<double>(sensorAlbedo_),
            {.unit = "W/m^2",
             .description = "albedo on each sensor's plane, CSS1..CSS8 "
                            "(Albedo.Albedo_Y_SensorIrradiance)",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.array("CSS_Y_Boresights_B", std::span<double>(boresights_),
            {.description = "unit boresights of CSS1..CSS8, body frame, x,y,z each (for Albedo)",
             .kind = FieldKind::Output});
    publishWing(p, "SAG1", wing1_);
    publishWing(p, "SAG2", wing2_);
    p.field("CSS_P_PanelShadows", panelShadows_,
            {.description = "the solar array wings cast shadows on the sensors",
             .kind = FieldKind::Parameter});
    p.field("CSS_Y_Valid", valid_,
            {.description = "health: no sensor failed and the inputs are finite",
             .kind = FieldKind::Output});
    p.array(
        "CSS_Y_Currents", std::span<double>(currents_),
        {.unit = "mA", .description = "CSS1..CSS8 currents, in order", .kind = FieldKind::Output});
    // What the assembly feeds each sensor, and what it gathers from them.
    const std::vector<std::string> wings = {
        "CSS_U_SunVector_B", "CSS_P_PanelShadows", "CSS_U_SAG1Angle",  "CSS_U_SAG1Offset",
        "CSS_U_SAG1Width",   "CSS_U_SAG1Height",   "CSS_U_SAG1Side",   "CSS_U_SAG2Angle",
        "CSS_U_SAG2Offset",  "CSS_U_SAG2Width",    "CSS_U_SAG2Height", "CSS_U_SAG2Side"};
    std::vector<std::string> currents, boresights;
    std::vector<std::string> valid = {"CSS_U_SunVector_B", "CSS_U_Irradiance", "CSS_U_Albedo_B"};
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        const std::string css = "CSS" + std::to_string(i + 1) + ".";
        p.dependsOn(css + "CSS_U_SunVector_B", {"CSS_U_SunVector_B"});
        p.dependsOn(css + "CSS_U_Irradiance", {"CSS_U_Irradiance"});
        p.dependsOn(css + "CSS_U_Albedo_B", {"CSS_U_Albedo_B"});
        p.dependsOn(css + "CSS_U_AlbedoIrradiance", {"CSS_U_SensorAlbedo"});
        auto shadow = wings;
        shadow.push_back(css + "CSS_P_Position_B");
        p.dependsOn(css + "CSS_U_PanelShadow", shadow);
        currents.push_back(css + "CSS_Y_Current");
        boresights.push_back(css + "CSS_P_Boresight_B");
        valid.push_back(css + "CSS_P_Failed");
    }
    p.dependsOn("CSS_Y_Currents", currents);
    p.dependsOn("CSS_Y_Boresights_B", boresights);
    p.dependsOn("CSS_Y_Valid", valid);
    p.entryPoint(
        "Step", [this] { step(); }, "cast the wings' shadows, run CSS1..CSS8");
}

void CssAssemblyShadow::connect() {
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        const CoarseSunSensor& s = *sensors_[i];
        intoSensor_[i] = {
            FieldLink{&field("CSS_U_SunVector_B"), &s.field("CSS_U_SunVector_B")},
            FieldLink{&field("CSS_U_Irradiance"), &s.field("CSS_U_Irradiance")},
            FieldLink{&field("CSS_U_Albedo_B"), &s.field("CSS_U_Albedo_B")},
        };
        panelShadowInput_[i] = &s.field("CSS_U_PanelShadow");
        albedoInput_[i] = &s.field("CSS_U_AlbedoIrradiance");
        currentOutput_[i] = &s.field("CSS_Y_Current");
    }
}

void CssAssemblyShadow::step() {
    const SolarPanelGeometry wings[] = {wing1_.geometry(), wing2_.geometry()};
    const double sunLength = sunVector_.norm();
    const Eigen::Vector3d sun =
        sunLength > 0.0 ? Eigen::Vector3d(sunVector_ / sunLength) : Eigen::Vector3d::Zero();
    valid_ = std::isfinite(sunLength) && std::isfinite(irradiance_) && albedo_.allFinite();
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        CoarseSunSensor& s = *sensors_[i];
        for (const FieldLink& link : intoSensor_[i]) link.transfer();
        bool shadowed = false;
        if (panelShadows_ && sunLength > 0.0) {
            for (const SolarPanelGeometry& wing : wings) {
                shadowed = shadowed || wing.blocksRay(s.position(), sun);
            }
        }
        // Written as a link would write it; prepareInputs then restores a forced value.
        std::memcpy(panelShadowInput_[i]->data(), &shadowed, sizeof(shadowed));
        std::memcpy(albedoInput_[i]->data(), &sensorAlbedo_[i], sizeof(double));
        s.prepareInputs();
        s.step();
        // The current the sensor shows (its forced value where forced), as a link would read it.
        std::memcpy(&currents_[i], currentOutput_[i]->effectiveElement(0), sizeof(double));
        const Eigen::Vector3d b = s.boresight().normalized();
        for (std::size_t k = 0; k < 3; ++k)
            boresights_[3 * i + k] = b[static_cast<Eigen::Index>(k)];
        valid_ = valid_ && !s.failed();
    }
}

}  // namespace leme::models
