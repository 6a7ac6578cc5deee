#include "kernel/model_registry.h"
#include "models/environment/eclipse.h"
#include "models/environment/frame_rotation.h"
#include "models/environment/geomag_dipole.h"
#include "models/environment/magnetometer.h"
#include "models/environment/monitor.h"
#include "models/environment/sun.h"
#include "models/environment/sun_irradiance.h"
#include "models/register_models.h"

namespace leme::models {

void registerEnvironmentModels(ModelRegistry& registry) {
    registry.addType<Sun>("Sun", "Sun position in J2000 (Michalsky 1988)");
    registry.addType<Eclipse>("Eclipse",
                              "Earth umbra (conical) and shadow fraction of the Sun's disc");
    registry.addType<SunIrradiance>("SunIrradiance", "solar irradiance by distance and shadow");
    registry.addType<GeomagDP>("GeomagDP", "geomagnetic dipole field (IGRF-12) in J2000");
    registry.addType<FrameRotation>(
        "FrameRotation", "J2000 vector to body frame by the attitude quaternion, with injection");
    registry.addType<Magnetometer>("MGM", "magnetometer: bias, seeded noise, health");
    registry.addType<Monitor>("Monitor", "Sun determination and pointing errors");
}

}  // namespace leme::models
