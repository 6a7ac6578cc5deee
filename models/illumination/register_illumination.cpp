#include "kernel/model_registry.h"
#include "models/illumination/albedo.h"
#include "models/illumination/coarse_sun_sensor.h"
#include "models/illumination/css_assembly_shadow.h"
#include "models/illumination/solar_array_generator.h"
#include "models/register_models.h"

namespace leme::models {

namespace {
template <typename T>
ModelRegistry::Factory factoryOf() {
    return [](const std::string& name) { return std::make_unique<T>(name); };
}
}  // namespace

void registerIlluminationModels(ModelRegistry& registry) {
    registry.add("Albedo", factoryOf<Albedo>(),
                 "Earth albedo on a lat/lon grid (Bhanderi 2005); AlbedoMain, AlbedoSC");
    registry.add("CSS", factoryOf<CoarseSunSensor>(), "one coarse Sun sensor, cosine law, 0-1 mA");
    registry.add("CSSAsbShadow", factoryOf<CssAssemblyShadow>(),
                 "eight CSS on the two-cube body, with the solar panels' shadows");
    registry.add("SAG", factoryOf<SolarArrayGenerator>(),
                 "solar array wing turning about body Y; current by incidence");
}

}  // namespace leme::models
