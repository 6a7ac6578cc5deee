#include "models/dynamics/star_tracker.h"

namespace leme::models {

void StarTracker::publish(Publisher& p) {
    p.field("STR_U_Attitude_J", trueAttitude_,
            {.description = "true attitude quaternion x,y,z,w, body relative to J2000 (link from "
                            "SCDyn_Y_Attitude_J)",
             .kind = FieldKind::Input});
    p.field("STR_P_Misalignment_B", misalignment_,
            {.unit = "rad",
             .description = "fixed error rotation (rotation vector), body frame",
             .kind = FieldKind::Parameter});
    p.field("STR_P_NoiseStdDev", noiseSigma_,
            {.unit = "rad",
             .description = "standard deviation of the error angle per body axis",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("STR_P_Seed", seed_,
            {.description = "seed of the noise generator (a new value reseeds at the next Step)",
             .kind = FieldKind::Parameter});
    p.field("STR_Y_Attitude_J", measuredAttitude_,
            {.description = "measured attitude quaternion x,y,z,w, body relative to J2000",
             .kind = FieldKind::Output});
    p.field(
        "STR_Y_Valid", valid_,
        {.description = "health flag; force false to inject a failure", .kind = FieldKind::Output});
    p.dependsOn("STR_Y_Attitude_J",
                {"STR_U_Attitude_J", "STR_P_Misalignment_B", "STR_P_NoiseStdDev", "STR_P_Seed"});
    p.entryPoint(
        "Step", [this] { step(); }, "take an attitude measurement");
}

void StarTracker::initialise() {
    noise_.useSeed(seed_);
    measure(misalignment_);
}

void StarTracker::step() {
    noise_.useSeed(seed_);
    measure(misalignment_ + noise_.draw3(noiseSigma_));
    valid_ = true;
}

void StarTracker::measure(const Eigen::Vector3d& error) {
    const double angle = error.norm();
    const Eigen::Quaterniond turn =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, error / angle))
                    : Eigen::Quaterniond::Identity();
    measuredAttitude_ = (trueAttitude_.normalized() * turn).normalized();
}

}  // namespace leme::models
