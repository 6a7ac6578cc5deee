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

void registerDynamicsModels(ModelRegistry& registry) {
    registry.addType<SCDynamics>("SCDynamics",
                                 "rigid-body attitude (RK4 or CVODE) and two-body Kepler orbit");
    registry.addType<ReactionWheels>("ReactionWheels",
                                     "three orthogonal reaction wheels, torque and speed limited");
    registry.addType<Gyro>("Gyro", "rate gyro: body rate + bias + seeded noise");
    registry.addType<StarTracker>("STR",
                                  "star tracker: attitude with misalignment and seeded noise");
    registry.addType<Gps>("GPS", "GPS receiver: position and velocity with noise");
}

}  // namespace leme::models
