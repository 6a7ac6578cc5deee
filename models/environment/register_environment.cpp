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

namespace {
template <typename T>
ModelRegistry::Factory factoryOf() {
    return [](const std::string& name) { return std::make_unique<T>(name); };
}
}  // namespace

void registerEnvironmentModels(ModelRegistry& registry) {
    registry.add("Sun", factoryOf<Sun>(), "Sun position in J2000 (Michalsky 1988)");
    registry.add("Eclipse", factoryOf<Eclipse>(),
                 "Earth umbra (conical) and shadow fraction of the Sun's disc");
    registry.add("SunIrradiance", factoryOf<SunIrradiance>(),
                 "solar irradiance by distance and shadow");
    registry.add("GeomagDP", factoryOf<GeomagDP>(), "geomagnetic dipole field (IGRF-12) in J2000");
    registry.add("FrameRotation", factoryOf<FrameRotation>(),
                 "J2000 vector to body frame by the attitude quaternion, with injection");
    registry.add("MGM", factoryOf<Magnetometer>(), "magnetometer: bias, seeded noise, health");
    registry.add("Monitor", factoryOf<Monitor>(), "Sun determination and pointing errors");
}

}  // namespace leme::models
