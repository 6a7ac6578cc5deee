#include "models/obc/controller.h"

#include "models/obc/flight/attitude_control.h"
#include "models/obc/flight_bridge.h"

namespace leme::models {

namespace {
const std::vector<std::string> kModeNames = {"Standby", "SunPointing", "Nominal", "Inertial"};
}  // namespace

void Controller::publish(Publisher& p) {
    p.field("Ctrl_U_SunVector_B", sunVector_,
            {.description = "determined Sun, body frame (SunDet_Y_SunVector_B)",
             .kind = FieldKind::Input});
    p.field("Ctrl_U_SunValid", sunValid_,
            {.description = "the Sun vector is this cycle's (SunDet_Y_Valid)",
             .kind = FieldKind::Input});
    p.field("Ctrl_U_Attitude_J", attitude_,
            {.description = "determined attitude x,y,z,w, body relative to J2000 "
                            "(AttDet_Y_Attitude_J)",
             .kind = FieldKind::Input});
    p.field(
        "Ctrl_U_AttitudeValid", attitudeValid_,
        {.description = "the attitude is this cycle's (AttDet_Y_Valid)", .kind = FieldKind::Input});
    p.field("Ctrl_U_Rate_B", rate_,
            {.unit = "rad/s",
             .description = "measured body rate (Gyro_Y_Rate_B), for the derivative term",
             .kind = FieldKind::Input});
    p.field("Ctrl_U_RateValid", rateValid_,
            {.description = "the rate is usable (Gyro_Y_Valid); without it no derivative term",
             .kind = FieldKind::Input});
    p.field("Ctrl_U_Position_J", position_,
            {.unit = "m",
             .description = "navigation position, J2000 (GPS_Y_Position_J)",
             .kind = FieldKind::Input});
    p.field("Ctrl_U_Velocity_J", velocity_,
            {.unit = "m/s",
             .description = "navigation velocity, J2000 (GPS_Y_Velocity_J)",
             .kind = FieldKind::Input});
    p.field(
        "Ctrl_U_NavigationValid", navigationValid_,
        {.description = "the navigation fix is usable (GPS_Y_Valid)", .kind = FieldKind::Input});
    p.enumeration("Ctrl_P_Mode", modeParameter_,
                  {.description = "0 stand-by: no torque; 1 Sun pointing: body +X to the "
                                  "determined Sun; 2 nominal: +Z to nadir, +X along the velocity; "
                                  "3 inertial: to Ctrl_P_TargetQuaternion",
                   .kind = FieldKind::Parameter,
                   .enumNames = kModeNames});
    p.field("Ctrl_P_Kp", kp_,
            {.unit = "N m/rad",
             .description = "proportional gain on the attitude error angle",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Ctrl_P_Kd", kd_,
            {.unit = "N m s/rad",
             .description = "derivative gain on the rate error",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Ctrl_P_TorqueLimit", torqueLimit_,
            {.unit = "N m",
             .description = "largest torque norm commanded; 0: unlimited",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("Ctrl_P_TargetQuaternion", target_,
            {.description = "inertial mode target x,y,z,w, body relative to J2000",
             .kind = FieldKind::Parameter});
    p.enumeration("Ctrl_Y_Mode", mode_,
                  {.description = "the mode in force (Ctrl_P_Mode), for the FDIR",
                   .kind = FieldKind::Output,
                   .enumNames = kModeNames});
    p.field(
        "Ctrl_Y_Torque_B", torque_,
        {.unit = "N m", .description = "commanded torque, body frame", .kind = FieldKind::Output});
    p.field("Ctrl_Y_AttitudeError_B", error_,
            {.unit = "rad",
             .description = "rotation vector from the current to the target attitude, body frame",
             .kind = FieldKind::Output});
    p.field("Ctrl_Y_PointingError", pointingError_,
            {.unit = "rad",
             .description = "angle from the determined to the target attitude (Sun pointing: "
                            "from +X to the determined Sun)",
             .kind = FieldKind::Output,
             .min = 0.0,
             .max = 3.141592653589793});
    p.field("Ctrl_Y_Active", active_,
            {.description = "the mode had its references and commanded a torque",
             .kind = FieldKind::Output});
    // The law follows the mode parameter (Ctrl_Y_Mode reports it for the FDIR); the flight
    // core computes the error, the torque and the rest together from the inputs.
    const std::vector<std::string> references = {
        "Ctrl_P_Mode",       "Ctrl_P_TargetQuaternion", "Ctrl_U_SunVector_B",
        "Ctrl_U_SunValid",   "Ctrl_U_Attitude_J",       "Ctrl_U_AttitudeValid",
        "Ctrl_U_Position_J", "Ctrl_U_Velocity_J",       "Ctrl_U_NavigationValid"};
    std::vector<std::string> torque = references;
    torque.insert(torque.end(), {"Ctrl_P_Kp", "Ctrl_P_Kd", "Ctrl_P_TorqueLimit", "Ctrl_U_Rate_B",
                                 "Ctrl_U_RateValid"});
    p.dependsOn("Ctrl_Y_Mode", {"Ctrl_P_Mode"});
    p.dependsOn("Ctrl_Y_AttitudeError_B", references);
    p.dependsOn("Ctrl_Y_PointingError", references);
    p.dependsOn("Ctrl_Y_Active", references);
    p.dependsOn("Ctrl_Y_Torque_B", torque);
    p.entryPoint(
        "Step", [this] { step(); }, "command the torque for the current mode");
}

void Controller::step() {
    mode_ = modeParameter_;
    const attitude_control_params params{modeParameter_, toFlight(kp_), toFlight(kd_),
                                         toFlight(torqueLimit_), toFlight(target_)};
    const attitude_control_inputs inputs{
        toFlight(sunVector_),   sunValid_ ? 1 : 0,   toFlight(attitude_),
        attitudeValid_ ? 1 : 0, toFlight(rate_),     rateValid_ ? 1 : 0,
        toFlight(position_),    toFlight(velocity_), navigationValid_ ? 1 : 0};
    attitude_control_outputs outputs{};
    attitude_control_step(&params, &inputs, &outputs);
    torque_ = toEigen(outputs.torque_b);
    error_ = toEigen(outputs.error_b);
    pointingError_ = static_cast<double>(outputs.pointing_error);
    active_ = outputs.active != 0;
}

}  // namespace leme::models
