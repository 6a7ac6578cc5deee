#include "kernel/model_registry.h"
#include "models/register_models.h"

namespace leme::models {

void registerEnvironmentModels(ModelRegistry& /*registry*/) {}

}  // namespace leme::models
