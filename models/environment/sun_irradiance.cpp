#include "models/environment/sun_irradiance.h"

#include <algorithm>

namespace leme::models {

void SunIrradiance::publish(Publisher& p) {
    p.field("SunIrr_U_SunPosition_J", sunPosition_,
            {.unit = "m",
             .description = "Sun position from the Earth centre, J2000",
             .kind = FieldKind::Input});
    p.field("SunIrr_U_Position_J", position_,
            {.unit = "m",
             .description = "spacecraft position from the Earth centre, J2000",
             .kind = FieldKind::Input});
    p.field("SunIrr_U_Eclipse", eclipse_,
            {.description = "spacecraft in the umbra: no irradiance", .kind = FieldKind::Input});
    p.field("SunIrr_U_ShadowFraction", shadowFraction_,
            {.unit = "-",
             .description = "fraction of the Sun's disc hidden (penumbra)",
             .kind = FieldKind::Input,
             .min = 0.0,
             .max = 1.0});
    p.field("SunIrr_P_SolarConstant", solarConstant_,
            {.unit = "W/m^2",
             .description = "total solar irradiance at 1 AU",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 2000.0});
    p.field("SunIrr_Y_Irradiance", irradiance_,
            {.unit = "W/m^2",
             .description = "solar irradiance at the spacecraft",
             .kind = FieldKind::Output,
             .min = 0.0});
    // Inputs only: the links bring the Eclipse model's forced status and fraction.
    p.dependsOn("SunIrr_Y_Irradiance",
                {"SunIrr_U_SunPosition_J", "SunIrr_U_Position_J", "SunIrr_U_Eclipse",
                 "SunIrr_U_ShadowFraction", "SunIrr_P_SolarConstant"});
    p.entryPoint(
        "Step", [this] { step(); }, "irradiance at the current distance and shadow");
}

void SunIrradiance::step() {
    if (eclipse_) {
        irradiance_ = 0.0;
        return;
    }
    const double distanceAu = (sunPosition_ - position_).norm() / kAstronomicalUnit;
    const double lit = 1.0 - std::clamp(shadowFraction_, 0.0, 1.0);
    irradiance_ = distanceAu > 0.0 ? solarConstant_ * lit / (distanceAu * distanceAu) : 0.0;
}

}  // namespace leme::models
