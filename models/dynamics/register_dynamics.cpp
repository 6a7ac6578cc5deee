#include "kernel/model_registry.h"
#include "models/register_models.h"

namespace leme::models {

void registerDynamicsModels(ModelRegistry& /*registry*/) {}

}  // namespace leme::models
