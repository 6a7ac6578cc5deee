#include "models/environment/eclipse.h"

#include "models/environment/shadow_geometry.h"

namespace leme::models {

void Eclipse::publish(Publisher& p) {
    p.field("Eclipse_U_SunPosition_J", sunPosition_,
            {.unit = "m",
             .description = "Sun position from the Earth centre, J2000",
             .kind = FieldKind::Input});
    p.field("Eclipse_U_Position_J", position_,
            {.unit = "m",
             .description = "spacecraft position from the Earth centre, J2000",
             .kind = FieldKind::Input});
    p.field("Eclipse_P_EarthRadius", earthRadius_,
            {.unit = "m",
             .description = "radius of the shadowing Earth (a sphere)",
             .kind = FieldKind::Parameter,
             .min = 1.0,
             .max = 1e8});
    p.field("Eclipse_P_SunRadius", sunRadius_,
            {.unit = "m",
             .description = "radius of the Sun's photosphere",
             .kind = FieldKind::Parameter,
             .min = 1.0,
             .max = 1e10});
    p.field("Eclipse_Y_Status", status_,
            {.description = "true when the spacecraft is in the umbra (Sun fully hidden)",
             .kind = FieldKind::Output});
    p.field("Eclipse_Y_Penumbra", penumbra_,
            {.description = "true when part, not all, of the Sun's disc is hidden",
             .kind = FieldKind::Output});
    p.field("Eclipse_Y_ShadowFraction", shadowFraction_,
            {.unit = "-",
             .description = "fraction of the Sun's disc hidden by the Earth: 0 lit, 1 umbra",
             .kind = FieldKind::Output,
             .min = 0.0,
             .max = 1.0});
    p.entryPoint(
        "Step", [this] { step(); }, "shadow condition at the current positions");
}

void Eclipse::step() {
    const EarthShadow shadow = earthShadow(sunPosition_, position_, earthRadius_, sunRadius_);
    status_ = shadow.umbra;
    shadowFraction_ = shadow.fraction;
    penumbra_ = !shadow.umbra && shadow.fraction > 0.0;
}

}  // namespace leme::models
