#include <memory>
#include <string>

#include "kernel/model_registry.h"
#include "models/dynamics/gps.h"
#include "models/dynamics/gyro.h"
#include "models/dynamics/reaction_wheels.h"
#include "models/dynamics/sc_dynamics.h"
#include "models/dynamics/star_tracker.h"
#include "models/register_models.h"

namespace leme::models {

namespace {
template <typename T>
ModelRegistry::Factory factoryOf() {
    return [](const std::string& name) { return std::make_unique<T>(name); };
}
}  // namespace

void registerDynamicsModels(ModelRegistry& registry) {
    registry.add("SCDynamics", factoryOf<SCDynamics>(),
                 "rigid-body attitude (RK4 or CVODE) and two-body Kepler orbit");
    registry.add("ReactionWheels", factoryOf<ReactionWheels>(),
                 "three orthogonal reaction wheels, torque and speed limited");
    registry.add("Gyro", factoryOf<Gyro>(), "rate gyro: body rate + bias + seeded noise");
    registry.add("STR", factoryOf<StarTracker>(),
                 "star tracker: attitude with misalignment and seeded noise");
    registry.add("GPS", factoryOf<Gps>(), "GPS receiver: position and velocity with noise");
}

}  // namespace leme::models
