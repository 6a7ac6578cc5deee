#include "kernel/model_registry.h"
#include "models/register_models.h"

namespace leme::models {

void registerIlluminationModels(ModelRegistry& /*registry*/) {}

}  // namespace leme::models
