#include "kernel/model_registry.h"
#include "models/register_models.h"
#include "models/thermal/heater_controller.h"
#include "models/thermal/thermal_network.h"

namespace leme::models {

void registerThermalModels(ModelRegistry& registry) {
    registry.addType<thermal::ThermalNetwork>(
        "ThermalNetwork",
        "thermal network of diffusion and boundary nodes, linear and radiation conductors, heat "
        "loads and sunlight, described in its scenario block (docs/thermal.md; without a "
        "description: Table 6.10's tank with a heater load), solved by CVODE BDF");
    registry.addType<thermal::HeaterController>(
        "HeaterController",
        "bang-bang heater law of thesis Fig 6.54: two thermistor latches "
        "with bands and an inhibit node");
}

}  // namespace leme::models
