#include <memory>
#include <string>

#include "kernel/model_registry.h"
#include "models/hitl/obc_if.h"
#include "models/register_models.h"

namespace leme::models {

void registerHitlModels(ModelRegistry& registry) {
    registry.add(
        "ObcIF", [](const std::string& name) { return std::make_unique<ObcIF>(name); },
        "on-board computer in the loop: sensor frames out, commands in, over a serial port");
}

}  // namespace leme::models
