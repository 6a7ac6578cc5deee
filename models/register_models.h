#pragma once
// Registers every model type Leme ships with the factory, by the names scenarios use.

namespace leme {
class ModelRegistry;
}

namespace leme::models {

void registerTestingModels(ModelRegistry& registry);
void registerAllModels(ModelRegistry& registry);

}  // namespace leme::models
