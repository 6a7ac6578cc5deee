#include "models/thermal/heater_controller.h"

#include <stdexcept>

namespace leme::models::thermal {

void HeaterController::publish(Publisher& p) {
    p.field("Heater_U_Sensor1", sensor1_,
            {.unit = "K",
             .description =
                 "thermistor of latch STS1 (Fig 6.54 names T.150; scenarios/thermal wires T.25)",
             .kind = FieldKind::Input});
    p.field("Heater_U_Sensor2", sensor2_,
            {.unit = "K",
             .description =
                 "thermistor of latch STS2 (Fig 6.54 names T.25; scenarios/thermal wires T.150)",
             .kind = FieldKind::Input});
    p.field("Heater_U_InhibitTemperature", inhibitTemperature_,
            {.unit = "K",
             .description = "inhibit node (T.1, at the heater): above the limit, no heating",
             .kind = FieldKind::Input});
    p.field("Heater_P_Sensor1Upper", sensor1Upper_,
            {.unit = "K",
             .description = "STS1 opens above this (STS1_UB: 360 °C)",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Heater_P_Sensor1Lower", sensor1Lower_,
            {.unit = "K",
             .description = "STS1 closes below this (STS1_LB: 355 °C)",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Heater_P_Sensor2Upper", sensor2Upper_,
            {.unit = "K",
             .description = "STS2 opens above this (STS2_UB: 315.15 °C)",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Heater_P_Sensor2Lower", sensor2Lower_,
            {.unit = "K",
             .description = "STS2 closes below this (STS2_LB: 310.15 °C)",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Heater_P_InhibitLimit", inhibitLimit_,
            {.unit = "K",
             .description = "no heating while the inhibit node is above this (385 °C)",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Heater_P_Power", power_,
            {.unit = "W",
             .description = "heater power when on",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1e6});
    p.field("Heater_Y_Sts1", sts1_,
            {.description = "latch STS1: closed (true) until sensor 1 rises above its upper "
                            "limit, open until it falls below its lower one",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Heater_Y_Sts2", sts2_,
            {.description = "latch STS2, the same on sensor 2",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Heater_Y_Inhibited", inhibited_,
            {.description = "the inhibit node is above its limit", .kind = FieldKind::Output});
    p.field("Heater_Y_On", on_,
            {.description = "heater on: STS1 and STS2 closed and not inhibited",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Heater_Y_Power", heaterPower_,
            {.unit = "W",
             .description = "heat the heater gives (Heater_P_Power when on, else 0)",
             .kind = FieldKind::Output});
    p.field("Heater_Y_Switches", switches_,
            {.description = "times Heater_Y_On changed since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.dependsOn("Heater_Y_Sts1",
                {"Heater_U_Sensor1", "Heater_P_Sensor1Upper", "Heater_P_Sensor1Lower"});
    p.dependsOn("Heater_Y_Sts2",
                {"Heater_U_Sensor2", "Heater_P_Sensor2Upper", "Heater_P_Sensor2Lower"});
    p.dependsOn("Heater_Y_Inhibited", {"Heater_U_InhibitTemperature", "Heater_P_InhibitLimit"});
    p.dependsOn("Heater_Y_On", {"Heater_Y_Sts1", "Heater_Y_Sts2", "Heater_Y_Inhibited"});
    p.dependsOn("Heater_Y_Power", {"Heater_Y_On", "Heater_P_Power"});
    p.dependsOn("Heater_Y_Switches", {"Heater_Y_On"});
    p.entryPoint(
        "Step", [this] { step(); }, "the bang-bang law of thesis Fig 6.54 on the current readings");
}

void HeaterController::step() {
    if (sensor1Lower_ > sensor1Upper_)
        throw std::runtime_error("Heater_P_Sensor1Lower is above Heater_P_Sensor1Upper");
    if (sensor2Lower_ > sensor2Upper_)
        throw std::runtime_error("Heater_P_Sensor2Lower is above Heater_P_Sensor2Upper");
    if (sensor1_ > sensor1Upper_) {
        sts1_ = false;
    } else if (sensor1_ < sensor1Lower_) {
        sts1_ = true;
    }
    if (sensor2_ > sensor2Upper_) {
        sts2_ = false;
    } else if (sensor2_ < sensor2Lower_) {
        sts2_ = true;
    }
    inhibited_ = inhibitTemperature_ > inhibitLimit_;
    // Each output from what readers see of the ones before it (a forced latch decides).
    on_ = effective(sts1_) && effective(sts2_) && !effective(inhibited_);
    const bool seen = effective(on_);
    heaterPower_ = seen ? power_ : 0.0;
    if (seen != lastSeenOn_) ++switches_;
    lastSeenOn_ = seen;
}

}  // namespace leme::models::thermal
