#include "kernel/model_registry.h"
#include "models/illumination/albedo.h"
#include "models/illumination/coarse_sun_sensor.h"
#include "models/illumination/css_assembly_shadow.h"
#include "models/illumination/solar_array_generator.h"
#include "models/register_models.h"

namespace leme::models {

void registerIlluminationModels(ModelRegistry& registry) {
    registry.addType<Albedo>(
        "Albedo", "Earth albedo on a lat/lon grid (Bhanderi 2005); AlbedoMain, AlbedoSC");
    registry.addType<CoarseSunSensor>("CSS", "one coarse Sun sensor, cosine law, 0-1 mA");
    registry.addType<CssAssemblyShadow>(
        "CSSAsbShadow", "eight CSS on the two-cube body, with the solar panels' shadows");
    registry.addType<SolarArrayGenerator>(
        "SAG", "solar array wing turning about body Y; current by incidence");
}

}  // namespace leme::models
