#pragma once
// Registers every model type Leme ships with the factory, by the names scenarios use.

namespace leme {
class ModelRegistry;
}

namespace leme::models {

void registerTestingModels(ModelRegistry& registry);
void registerDynamicsModels(ModelRegistry& registry);      // models/dynamics
void registerEnvironmentModels(ModelRegistry& registry);   // models/environment
void registerIlluminationModels(ModelRegistry& registry);  // models/illumination
void registerObcModels(ModelRegistry& registry);           // models/obc
void registerHitlModels(ModelRegistry& registry);          // models/hitl
void registerThermalModels(ModelRegistry& registry);       // models/thermal
void registerAllModels(ModelRegistry& registry);

}  // namespace leme::models
