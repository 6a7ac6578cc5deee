#include "models/environment/monitor.h"

#include <Eigen/Geometry>
#include <cmath>

#include "models/environment/astro_constants.h"

namespace leme::models {

namespace {
// atan2 of |a x b| and a . b stays accurate near 0 and pi, where acos of the dot product does
// not; vectors need not be unit. A zero vector gives 0 (no direction to compare).
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}
}  // namespace

void Monitor::publish(Publisher& p) {
    p.field(
        "Mon_U_DeterminedSun_B", determinedSun_,
        {.description = "Sun direction determined on board, body frame", .kind = FieldKind::Input});
    p.field("Mon_U_TrueSun_B", trueSun_,
            {.description = "true Sun direction, body frame", .kind = FieldKind::Input});
    p.field("Mon_Y_SunDetError", sunDetError_,
            {.unit = "rad",
             .description = "angle between the determined and the true Sun",
             .kind = FieldKind::Output,
             .min = 0.0,
             .max = kPi});
    p.field("Mon_Y_SunPointingError", sunPointingError_,
            {.unit = "rad",
             .description = "angle between body +X and the true Sun",
             .kind = FieldKind::Output,
             .min = 0.0,
             .max = kPi});
    p.dependsOn("Mon_Y_SunDetError", {"Mon_U_DeterminedSun_B", "Mon_U_TrueSun_B"});
    p.dependsOn("Mon_Y_SunPointingError", {"Mon_U_TrueSun_B"});
    p.entryPoint(
        "Step", [this] { step(); }, "errors at the current inputs");
}

void Monitor::step() {
    sunDetError_ = angleBetween(determinedSun_, trueSun_);
    sunPointingError_ = angleBetween(Eigen::Vector3d::UnitX(), trueSun_);
}

}  // namespace leme::models
