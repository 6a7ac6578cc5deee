#include "models/environment/magnetometer.h"

namespace leme::models {

void Magnetometer::publish(Publisher& p) {
    p.field(
        "MGM_U_Field_B", field_,
        {.unit = "T", .description = "true magnetic field, body frame", .kind = FieldKind::Input});
    p.field("MGM_P_Bias_B", bias_,
            {.unit = "T",
             .description = "constant measurement bias, body frame",
             .kind = FieldKind::Parameter,
             .min = -1e-3,
             .max = 1e-3});
    p.field("MGM_P_NoiseStd", noiseStd_,
            {.unit = "T",
             .description = "standard deviation of the white noise on each axis",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1e-3});
    p.field("MGM_P_Seed", seed_,
            {.description = "seed of the noise generator; changing it restarts the sequence",
             .kind = FieldKind::Parameter});
    p.field("MGM_Y_Field_B", measured_,
            {.unit = "T",
             .description = "measured magnetic field, body frame",
             .kind = FieldKind::Output});
    p.field("MGM_Y_Valid", valid_,
            {.description = "health flag: true while the sensor works (force false to fail it)",
             .kind = FieldKind::Output});
    p.dependsOn("MGM_Y_Field_B", {"MGM_U_Field_B", "MGM_P_Bias_B", "MGM_P_NoiseStd", "MGM_P_Seed"});
    // MGM_Y_Valid depends on nothing: the user forces it to fail the sensor.
    p.entryPoint(
        "Step", [this] { step(); }, "measure the field");
}

void Magnetometer::initialise() {
    generator_.seed(static_cast<std::uint64_t>(seed_));
    seededWith_ = seed_;
    step();
}

void Magnetometer::store(StateWriter& writer) const {
    writer.write(seededWith_);
    writer.writeEngine(generator_);
}

void Magnetometer::restore(StateReader& reader) {
    reader.read(seededWith_);
    reader.readEngine(generator_);
}

void Magnetometer::reseedIfChanged() {
    if (seed_ == seededWith_) return;
    generator_.seed(static_cast<std::uint64_t>(seed_));
    seededWith_ = seed_;
}

void Magnetometer::step() {
    reseedIfChanged();
    measured_ = field_ + bias_;
    if (noiseStd_ > 0.0) {
        // The distribution lives for one step only, so a value it caches never outlives the
        // step and the generator alone is the noise state that snapshots must keep.
        std::normal_distribution<double> normal(0.0, noiseStd_);
        for (int axis = 0; axis < 3; ++axis) measured_[axis] += normal(generator_);
    }
}

}  // namespace leme::models
