#include "models/dynamics/gps.h"

namespace leme::models {

void Gps::publish(Publisher& p) {
    p.field("GPS_U_Position_J", truePosition_,
            {.unit = "m",
             .description = "true position, J2000 (link from SCDyn_Y_Position_J)",
             .kind = FieldKind::Input});
    p.field("GPS_U_Velocity_J", trueVelocity_,
            {.unit = "m/s",
             .description = "true velocity, J2000 (link from SCDyn_Y_Velocity_J)",
             .kind = FieldKind::Input});
    p.field("GPS_P_PositionBias_J", positionBias_,
            {.unit = "m",
             .description = "constant position bias, J2000",
             .kind = FieldKind::Parameter});
    p.field("GPS_P_PositionNoiseStdDev", positionSigma_,
            {.unit = "m",
             .description = "standard deviation of the position noise per axis",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("GPS_P_VelocityNoiseStdDev", velocitySigma_,
            {.unit = "m/s",
             .description = "standard deviation of the velocity noise per axis",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("GPS_P_Seed", seed_,
            {.description = "seed of the noise generator (a new value reseeds at the next Step)",
             .kind = FieldKind::Parameter});
    p.field("GPS_Y_Position_J", measuredPosition_,
            {.unit = "m", .description = "measured position, J2000", .kind = FieldKind::Output});
    p.field("GPS_Y_Velocity_J", measuredVelocity_,
            {.unit = "m/s", .description = "measured velocity, J2000", .kind = FieldKind::Output});
    p.field(
        "GPS_Y_Valid", valid_,
        {.description = "health flag; force false to inject a failure", .kind = FieldKind::Output});
    p.dependsOn("GPS_Y_Position_J", {"GPS_U_Position_J", "GPS_P_PositionBias_J",
                                     "GPS_P_PositionNoiseStdDev", "GPS_P_Seed"});
    // One generator: the velocity noise is drawn after the position's.
    p.dependsOn("GPS_Y_Velocity_J",
                {"GPS_U_Velocity_J", "GPS_P_VelocityNoiseStdDev", "GPS_P_Seed"});
    p.entryPoint(
        "Step", [this] { step(); }, "take a position and velocity fix");
}

void Gps::initialise() {
    noise_.useSeed(seed_);
    measuredPosition_ = truePosition_ + positionBias_;
    measuredVelocity_ = trueVelocity_;
}

void Gps::step() {
    noise_.useSeed(seed_);
    measuredPosition_ = truePosition_ + positionBias_ + noise_.draw3(positionSigma_);
    measuredVelocity_ = trueVelocity_ + noise_.draw3(velocitySigma_);
    valid_ = true;
}

}  // namespace leme::models
