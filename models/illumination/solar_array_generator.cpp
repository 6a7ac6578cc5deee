#include "models/illumination/solar_array_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel/time_keeper.h"

namespace leme::models {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The angle in [0, 2 pi).
double wrapPositive(double angle) {
    const double wrapped = std::fmod(angle, kTwoPi);
    return wrapped < 0.0 ? wrapped + kTwoPi : wrapped;
}

// The shortest signed turn from `from` to `to`, in (-pi, pi].
double shortestTurn(double from, double to) {
    double turn = wrapPositive(to - from);
    if (turn > std::numbers::pi) turn -= kTwoPi;
    return turn;
}
}  // namespace

void SolarArrayGenerator::publish(Publisher& p) {
    p.field("SAG_U_CommandedAngle", commandedAngle_,
            {.unit = "rad",
             .description = "commanded wing angle about body +Y (BaptaController)",
             .kind = FieldKind::Input});
    p.field("SAG_U_SunVector_B", sunVector_,
            {.description = "direction to the Sun in the body frame, any length",
             .kind = FieldKind::Input});
    p.field("SAG_U_Irradiance", irradiance_,
            {.unit = "W/m^2",
             .description = "solar irradiance at the spacecraft (0 in eclipse)",
             .kind = FieldKind::Input,
             .min = 0.0});
    p.field("SAG_P_MaxRate", maxRate_,
            {.unit = "rad/s",
             .description = "maximum turn rate of the drive",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 10.0});
    p.field("SAG_P_Offset", offset_,
            {.unit = "m",
             .description = "body centre to the wing's inner edge, along side*Y",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 100.0});
    p.field("SAG_P_Width", width_,
            {.unit = "m",
             .description = "wing extent along Y",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 100.0});
    p.field("SAG_P_Height", height_,
            {.unit = "m",
             .description = "wing extent across Y, centred on the rotation axis",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 100.0});
    p.field("SAG_P_Side", side_,
            {.description = "+1: wing on +Y, -1: wing on -Y",
             .kind = FieldKind::Parameter,
             .min = -1,
             .max = 1});
    p.field("SAG_P_Efficiency", efficiency_,
            {.description = "cell conversion efficiency",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.0});
    p.field("SAG_P_PackingFactor", packingFactor_,
            {.description = "fraction of the wing area covered by cells",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.0});
    p.field("SAG_P_BusVoltage", busVoltage_,
            {.unit = "V",
             .description = "operating voltage that turns power into current",
             .kind = FieldKind::Parameter,
             .min = 1e-3,
             .max = 1000.0});
    p.field("SAG_Y_Angle", angle_,
            {.unit = "rad",
             .description = "wing angle about body +Y, in [0, 2 pi); 0: normal +X",
             .kind = FieldKind::Output,
             .state = true});
    p.field("SAG_Y_Current", current_,
            {.unit = "A",
             .description = "generated current, I = I_max cos(incidence) when lit",
             .kind = FieldKind::Output});
    p.field("SAG_Y_Incidence", incidence_,
            {.unit = "rad",
             .description = "angle between the wing normal and the Sun",
             .kind = FieldKind::Output});
    p.field("SAG_Y_Normal_B", normal_,
            {.description = "unit normal of the wing's cell side, body frame",
             .kind = FieldKind::Output});
    p.field("SAG_Y_Offset", offsetOut_,
            {.unit = "m",
             .description = "geometry for the CSS assembly: SAG_P_Offset",
             .kind = FieldKind::Output});
    p.field("SAG_Y_Width", widthOut_,
            {.unit = "m",
             .description = "geometry for the CSS assembly: SAG_P_Width",
             .kind = FieldKind::Output});
    p.field("SAG_Y_Height", heightOut_,
            {.unit = "m",
             .description = "geometry for the CSS assembly: SAG_P_Height",
             .kind = FieldKind::Output});
    p.field(
        "SAG_Y_Side", sideOut_,
        {.description = "geometry for the CSS assembly: SAG_P_Side", .kind = FieldKind::Output});
    // The angle turns from the wing's own memory; what follows from it reads the effective
    // angle and normal, so forcing either moves the rest.
    p.dependsOn("SAG_Y_Angle", {"SAG_U_CommandedAngle", "SAG_P_MaxRate"});
    p.dependsOn("SAG_Y_Normal_B", {"SAG_Y_Angle"});
    p.dependsOn("SAG_Y_Incidence", {"SAG_Y_Normal_B", "SAG_U_SunVector_B"});
    p.dependsOn("SAG_Y_Current",
                {"SAG_Y_Normal_B", "SAG_U_SunVector_B", "SAG_U_Irradiance", "SAG_P_Width",
                 "SAG_P_Height", "SAG_P_PackingFactor", "SAG_P_Efficiency", "SAG_P_BusVoltage"});
    p.dependsOn("SAG_Y_Offset", {"SAG_P_Offset"});
    p.dependsOn("SAG_Y_Width", {"SAG_P_Width"});
    p.dependsOn("SAG_Y_Height", {"SAG_P_Height"});
    p.dependsOn("SAG_Y_Side", {"SAG_P_Side"});
    p.entryPoint(
        "Step", [this] { step(); },
        "turn towards the commanded angle up to now, then compute the current");
}

SolarPanelGeometry SolarArrayGenerator::geometry() const {
    return {.angle = effective(angle_),
            .offset = offset_,
            .width = width_,
            .height = height_,
            .side = side_ < 0 ? -1 : 1};
}

void SolarArrayGenerator::initialise() {
    lastTime_ = time().simulationTime();
    angle_ = wrapPositive(angle_);
    updateOutputs();
}

void SolarArrayGenerator::step() {
    // The events at t bring the wing to t: it turns for the time since it last ran.
    const Nanoseconds now = time().simulationTime();
    const double dt = nanosecondsToSeconds(now - lastTime_);
    lastTime_ = now;
    const double reach = maxRate_ * dt;
    const double turn = std::clamp(shortestTurn(angle_, commandedAngle_), -reach, reach);
    angle_ = wrapPositive(angle_ + turn);
    updateOutputs();
}

void SolarArrayGenerator::updateOutputs() {
    const SolarPanelGeometry wing = geometry();
    normal_ = wing.normal();
    const Eigen::Vector3d normal = effective(normal_);
    const double sunLength = sunVector_.norm();
    const double cosIncidence = sunLength > 0.0 ? normal.dot(sunVector_) / sunLength : -1.0;
    incidence_ = std::acos(std::clamp(cosIncidence, -1.0, 1.0));
    const double area = width_ * height_ * packingFactor_;
    const double maxCurrent = efficiency_ * area * irradiance_ / busVoltage_;
    current_ = cosIncidence > 0.0 ? maxCurrent * cosIncidence : 0.0;
    offsetOut_ = offset_;
    widthOut_ = width_;
    heightOut_ = height_;
    sideOut_ = wing.side;
}

}  // namespace leme::models
