#include "models/obc/bapta_controller.h"

#include "models/obc/flight/bapta_control.h"
#include "models/obc/flight_bridge.h"

namespace leme::models {

namespace {
// Under 1e-3 of the Sun vector in the XZ plane (Sun within 0.06 deg of +-Y) the angle is noise.
constexpr double kMinProjection = 1e-3;
}  // namespace

void BaptaController::publish(Publisher& p) {
    p.field("Bapta_U_SunVector_B", sunVector_,
            {.description = "determined Sun, body frame (SunDet_Y_SunVector_B)",
             .kind = FieldKind::Input});
    p.field("Bapta_U_SunValid", sunValid_,
            {.description = "the Sun vector is this cycle's (SunDet_Y_Valid)",
             .kind = FieldKind::Input});
    p.field("Bapta_Y_CommandedAngle", commandedAngle_,
            {.unit = "rad",
             .description = "wing angle about body +Y, [0, 2 pi), normal (cos a, 0, -sin a) "
                            "towards the Sun; held while the Sun is unknown",
             .kind = FieldKind::Output,
             .min = 0.0,
             .max = 6.283185307179586,
             .state = true});
    p.dependsOn("Bapta_Y_CommandedAngle", {"Bapta_U_SunVector_B", "Bapta_U_SunValid"});
    p.entryPoint(
        "Step", [this] { step(); }, "command the wing angle facing the determined Sun");
}

void BaptaController::step() {
    const bapta_params params{toFlight(kMinProjection)};
    const bapta_inputs inputs{toFlight(sunVector_), sunValid_ ? 1 : 0};
    bapta_state state{toFlight(commandedAngle_)};
    bapta_outputs outputs{};
    bapta_step(&params, &inputs, &state, &outputs);
    commandedAngle_ = static_cast<double>(outputs.commanded_angle);
}

}  // namespace leme::models
