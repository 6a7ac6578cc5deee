#include "models/dynamics/gyro.h"

namespace leme::models {

void Gyro::publish(Publisher& p) {
    p.field("Gyro_U_Rate_B", trueRate_,
            {.unit = "rad/s",
             .description = "true body rate (link from SCDyn_Y_Rate_B)",
             .kind = FieldKind::Input});
    p.field("Gyro_P_Bias_B", bias_,
            {.unit = "rad/s",
             .description = "constant rate bias per body axis",
             .kind = FieldKind::Parameter});
    p.field("Gyro_P_NoiseStdDev", noiseSigma_,
            {.unit = "rad/s",
             .description = "standard deviation of the white noise per sample",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Gyro_P_Seed", seed_,
            {.description = "seed of the noise generator (a new value reseeds at the next Step)",
             .kind = FieldKind::Parameter});
    p.field("Gyro_Y_Rate_B", measuredRate_,
            {.unit = "rad/s",
             .description = "measured body rate: true + bias + noise",
             .kind = FieldKind::Output});
    p.field(
        "Gyro_Y_Valid", valid_,
        {.description = "health flag; force false to inject a failure", .kind = FieldKind::Output});
    p.dependsOn("Gyro_Y_Rate_B",
                {"Gyro_U_Rate_B", "Gyro_P_Bias_B", "Gyro_P_NoiseStdDev", "Gyro_P_Seed"});
    p.entryPoint(
        "Step", [this] { step(); }, "take a rate measurement");
}

void Gyro::initialise() {
    noise_.useSeed(seed_);
    measuredRate_ = trueRate_ + bias_;
}

void Gyro::step() {
    noise_.useSeed(seed_);
    measuredRate_ = trueRate_ + bias_ + noise_.draw3(noiseSigma_);
    valid_ = true;
}

}  // namespace leme::models
