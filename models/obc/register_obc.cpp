#include "kernel/model_registry.h"
#include "models/register_models.h"

namespace leme::models {

void registerObcModels(ModelRegistry& /*registry*/) {}

}  // namespace leme::models
