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
    statusField_ = &field("Eclipse_Y_Status");  // whether it is forced decides the shadow
    p.field("Eclipse_Y_Penumbra", penumbra_,
            {.description = "true when part, not all, of the Sun's disc is hidden",
             .kind = FieldKind::Output});
    p.field("Eclipse_Y_ShadowFraction", shadowFraction_,
            {.unit = "-",
             .description = "fraction of the Sun's disc hidden by the Earth: 0 lit, 1 umbra",
             .kind = FieldKind::Output,
             .min = 0.0,
             .max = 1.0});
    const std::vector<std::string> geometry = {"Eclipse_U_SunPosition_J", "Eclipse_U_Position_J",
                                               "Eclipse_P_EarthRadius", "Eclipse_P_SunRadius"};
    p.dependsOn("Eclipse_Y_Status", geometry);
    auto withStatus = geometry;
    withStatus.push_back("Eclipse_Y_Status");
    p.dependsOn("Eclipse_Y_ShadowFraction", withStatus);
    p.dependsOn("Eclipse_Y_Penumbra", {"Eclipse_Y_Status", "Eclipse_Y_ShadowFraction"});
    p.entryPoint(
        "Step", [this] { step(); }, "shadow condition at the current positions");
}

void Eclipse::step() {
    const EarthShadow shadow = earthShadow(sunPosition_, position_, earthRadius_, sunRadius_);
    status_ = shadow.umbra;
    shadowFraction_ = shadow.fraction;
    // A forced status decides the shadow: false is fully lit, true the umbra.
    const bool umbra = effective(status_);
    if (statusField_->anyForced()) shadowFraction_ = umbra ? 1.0 : 0.0;
    penumbra_ = !umbra && effective(shadowFraction_) > 0.0;
}

}  // namespace leme::models
