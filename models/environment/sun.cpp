#include "models/environment/sun.h"

#include "kernel/time_keeper.h"
#include "models/environment/astro_constants.h"
#include "models/environment/solar_ephemeris.h"

namespace leme::models {

void Sun::publish(Publisher& p) {
    p.field("Sun_Y_Position_J", position_,
            {.unit = "m",
             .description = "Sun position from the Earth centre, J2000 (mean equator and equinox)",
             .kind = FieldKind::Output});
    p.field("Sun_Y_Direction_J", direction_,
            {.description = "unit vector from the Earth centre to the Sun, J2000",
             .kind = FieldKind::Output,
             .min = -1.0,
             .max = 1.0});
    p.field("Sun_Y_Distance", distance_,
            {.unit = "m",
             .description = "Earth centre to Sun centre distance",
             .kind = FieldKind::Output,
             .min = 0.0});
    p.field("Sun_Y_DistanceAu", distanceAu_,
            {.unit = "AU",
             .description = "Earth centre to Sun centre distance in AU",
             .kind = FieldKind::Output,
             .min = 0.0});
    p.dependsOn("Sun_Y_Direction_J", {"Sun_Y_Position_J"});
    p.dependsOn("Sun_Y_Distance", {"Sun_Y_Position_J"});
    p.dependsOn("Sun_Y_DistanceAu", {"Sun_Y_Distance"});
    p.entryPoint(
        "Step", [this] { step(); }, "Sun position at the current epoch time (TT)");
}

void Sun::step() {
    position_ = michalskySunJ2000(time().julianDateTt());
    // Derived from what readers see, so a forced position (or distance) moves them.
    const Eigen::Vector3d p = effective(position_);
    distance_ = p.norm();
    distanceAu_ = effective(distance_) / kAstronomicalUnit;
    direction_ = p / p.norm();  // unit even when the distance alone is forced
}

}  // namespace leme::models
