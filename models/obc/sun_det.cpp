#include "models/obc/sun_det.h"

#include <cmath>

#include "models/obc/flight_bridge.h"

namespace leme::models {

SunDet::SunDet(std::string name) : Model(std::move(name)) {
    // CSS1..CSS8 of the CSS assembly: the outward diagonals of the platform cube, in the order
    // +X+Y+Z, +X+Y-Z, +X-Y+Z, +X-Y-Z, -X+Y+Z, -X+Y-Z, -X-Y+Z, -X-Y-Z.
    const double k = 1.0 / std::sqrt(3.0);
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        boresights_[3 * i + 0] = (i & 4U) != 0 ? -k : k;
        boresights_[3 * i + 1] = (i & 2U) != 0 ? -k : k;
        boresights_[3 * i + 2] = (i & 1U) != 0 ? -k : k;
    }
}

void SunDet::publish(Publisher& p) {
    p.array("SunDet_U_Currents", currents_,
            {.unit = "mA",
             .description = "CSS1..CSS8 currents (CSSAsbShadow.CSS_Y_Currents)",
             .kind = FieldKind::Input});
    p.array("SunDet_P_Boresights_B", boresights_,
            {.description = "sensor normals, body frame: x, y, z of CSS1, then CSS2, ... CSS8",
             .kind = FieldKind::Parameter,
             .min = -1.0,
             .max = 1.0});
    p.field("SunDet_P_MaxCurrent", maxCurrent_,
            {.unit = "mA",
             .description = "sensor current at normal incidence (the cosine law's scale)",
             .kind = FieldKind::Parameter,
             .min = 1e-6});
    p.field("SunDet_P_CurrentThreshold", currentThreshold_,
            {.unit = "mA",
             .description = "a sensor with no more current than this is dark",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("SunDet_P_MinElevation", minElevation_,
            {.unit = "rad",
             .description = "elevation mask: sensors that see the Sun lower over their plane are "
                            "left out (current / max current < sin(mask))",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.5707963267948966});
    p.field("SunDet_Y_SunVector_B", sunVector_,
            {.description = "unit vector to the Sun, body frame; the last one while invalid",
             .kind = FieldKind::Output,
             .state = true});
    p.field("SunDet_Y_Valid", valid_,
            {.description = "at least one lit sensor: the vector is this cycle's",
             .kind = FieldKind::Output});
    p.field("SunDet_Y_SensorsUsed", sensorsUsed_,
            {.description = "lit sensors that entered the least squares",
             .kind = FieldKind::Output,
             .min = 0,
             .max = static_cast<double>(kSensorCount)});
    // The vector is held from the model's own memory while dark; all three come from the lit
    // sensors of this cycle.
    const std::vector<std::string> lit = {"SunDet_U_Currents", "SunDet_P_Boresights_B",
                                          "SunDet_P_MaxCurrent", "SunDet_P_CurrentThreshold",
                                          "SunDet_P_MinElevation"};
    p.dependsOn("SunDet_Y_SunVector_B", lit);
    p.dependsOn("SunDet_Y_Valid", lit);
    p.dependsOn("SunDet_Y_SensorsUsed", lit);
    p.entryPoint(
        "Step", [this] { step(); }, "determine the Sun vector from the CSS currents");
}

void SunDet::step() {
    sun_det_params params{};
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        params.boresight_b[i] = {toFlight(boresights_[3 * i]), toFlight(boresights_[3 * i + 1]),
                                 toFlight(boresights_[3 * i + 2])};
    }
    params.max_current = toFlight(maxCurrent_);
    params.current_threshold = toFlight(currentThreshold_);
    params.min_elevation = toFlight(minElevation_);
    sun_det_inputs inputs{};
    for (std::size_t i = 0; i < kSensorCount; ++i) inputs.current[i] = toFlight(currents_[i]);
    sun_det_state state{toFlight(sunVector_)};
    sun_det_outputs outputs{};
    sun_det_step(&params, &inputs, &state, &outputs);
    sunVector_ = toEigen(outputs.sun_b);
    valid_ = outputs.valid != 0;
    sensorsUsed_ = outputs.sensors_used;
}

}  // namespace leme::models
