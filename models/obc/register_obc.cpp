#include <memory>
#include <string>

#include "kernel/model_registry.h"
#include "models/obc/att_det.h"
#include "models/obc/bapta_controller.h"
#include "models/obc/controller.h"
#include "models/obc/fdir_monitor.h"
#include "models/obc/sun_det.h"
#include "models/obc/sun_det_mlp.h"
#include "models/obc/sun_det_select.h"
#include "models/register_models.h"

namespace leme::models {

namespace {
template <typename T>
ModelRegistry::Factory factoryOf() {
    return [](const std::string& name) { return std::make_unique<T>(name); };
}
}  // namespace

void registerObcModels(ModelRegistry& registry) {
    registry.add("SunDet", factoryOf<SunDet>(),
                 "on-board Sun vector: least squares over the lit CSS (Lopes et al. 2011)");
    registry.add("BaptaController", factoryOf<BaptaController>(),
                 "solar array angle about body Y facing the determined Sun");
    registry.add("Controller", factoryOf<Controller>(),
                 "PD attitude control: stand-by, Sun pointing, nominal (nadir), inertial");
    registry.add("AttDet", factoryOf<AttDet>(),
                 "attitude determination: STR, TRIAD (MGM + Sun), gyro propagation");
    registry.add("FDIR", factoryOf<FdirMonitor>(),
                 "FDIR rules at 1 Hz with persistence counters (a wing slewing towards its "
                 "command within FDIR_P_SagRate is no SAG error); selects the AttDet mode");
    registry.add("SunDetMLP", factoryOf<SunDetMLP>(),
                 "Sun vector from the CSS currents by a neural network (thesis 6.10; weights in "
                 "resources/mlp)");
    registry.add("SunDetSelect", factoryOf<SunDetSelect>(),
                 "the Sun determination in use, chosen live: least squares, MLP or a script");
}

}  // namespace leme::models
