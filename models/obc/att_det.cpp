#include "models/obc/att_det.h"

#include "kernel/time_keeper.h"
#include "models/obc/flight/attitude_determination.h"
#include "models/obc/flight_bridge.h"

namespace leme::models {

namespace {
const std::vector<std::string> kModeNames = {"NONE", "STR", "TRIAD", "GYRO"};
}  // namespace

void AttDet::publish(Publisher& p) {
    p.enumeration("AttDet_U_ModeCommand", modeCommand_,
                  {.description = "mode commanded by the FDIR (FDIR_Y_AttDetMode)",
                   .kind = FieldKind::Input,
                   .enumNames = kModeNames});
    p.field("AttDet_U_StrAttitude_J", strAttitude_,
            {.description = "star tracker quaternion x,y,z,w (STR_Y_Attitude_J)",
             .kind = FieldKind::Input});
    p.field("AttDet_U_StrValid", strValid_,
            {.description = "star tracker health (STR_Y_Valid)", .kind = FieldKind::Input});
    p.field("AttDet_U_MagField_B", magField_,
            {.unit = "T",
             .description = "measured magnetic field, body frame (MGM_Y_Field_B)",
             .kind = FieldKind::Input});
    p.field("AttDet_U_MagValid", magValid_,
            {.description = "magnetometer health (MGM_Y_Valid)", .kind = FieldKind::Input});
    p.field("AttDet_U_MagReference_J", magReference_,
            {.unit = "T",
             .description = "model field at the spacecraft, J2000 (GeomagDP_Y_Field_J)",
             .kind = FieldKind::Input});
    p.field("AttDet_U_SunVector_B", sunVector_,
            {.description = "determined Sun, body frame (SunDet_Y_SunVector_B)",
             .kind = FieldKind::Input});
    p.field("AttDet_U_SunValid", sunValid_,
            {.description = "the Sun vector is this cycle's (SunDet_Y_Valid)",
             .kind = FieldKind::Input});
    p.field("AttDet_U_SunReference_J", sunReference_,
            {.description = "Sun direction, J2000 (Sun_Y_Direction_J)", .kind = FieldKind::Input});
    p.field("AttDet_U_Rate_B", rate_,
            {.unit = "rad/s",
             .description = "measured body rate (Gyro_Y_Rate_B)",
             .kind = FieldKind::Input});
    p.field("AttDet_U_RateValid", rateValid_,
            {.description = "gyro health (Gyro_Y_Valid)", .kind = FieldKind::Input});
    p.field("AttDet_P_MinTriadAngle", minTriadAngle_,
            {.unit = "rad",
             .description = "TRIAD needs the Sun and the field at least this far from parallel",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.5707963267948966});
    p.enumeration("AttDet_Y_Mode", mode_,
                  {.description = "determination mode in force: 0 NONE, 1 STR, 2 TRIAD, 3 GYRO",
                   .kind = FieldKind::Output,
                   .enumNames = kModeNames});
    p.field("AttDet_Y_Attitude_J", attitude_,
            {.description = "determined attitude x,y,z,w, body relative to J2000",
             .kind = FieldKind::Output});
    p.field("AttDet_Y_Valid", valid_,
            {.description = "an attitude was determined (or propagated) this cycle",
             .kind = FieldKind::Output});
    p.field("AttDet_Y_Qinit", qinit_,
            {.description = "last valid quaternion x,y,z,w, the start of gyro propagation; "
                            "refreshed by every valid determination; [0,0,0,0]: none",
             .kind = FieldKind::Output,
             .state = true});
    // The attitude and Qinit are one value: this cycle's determination, or the propagation of
    // the model's own last one.
    const std::vector<std::string> inputs = {
        "AttDet_U_ModeCommand", "AttDet_U_StrAttitude_J", "AttDet_U_StrValid",
        "AttDet_U_MagField_B",  "AttDet_U_MagValid",      "AttDet_U_MagReference_J",
        "AttDet_U_SunVector_B", "AttDet_U_SunValid",      "AttDet_U_SunReference_J",
        "AttDet_U_Rate_B",      "AttDet_U_RateValid",     "AttDet_P_MinTriadAngle"};
    p.dependsOn("AttDet_Y_Mode", {"AttDet_U_ModeCommand"});
    p.dependsOn("AttDet_Y_Attitude_J", inputs);
    p.dependsOn("AttDet_Y_Valid", inputs);
    p.dependsOn("AttDet_Y_Qinit", inputs);
    p.entryPoint(
        "Step", [this] { step(); }, "determine the attitude in the commanded mode");
}

void AttDet::initialise() {
    hasRun_ = false;
    mode_ = modeCommand_;
}

void AttDet::step() {
    const Nanoseconds now = time().simulationTime();
    const double dt = hasRun_ ? static_cast<double>(now - lastTime_) * 1e-9 : 0.0;
    lastTime_ = now;
    hasRun_ = true;

    const attdet_params params{toFlight(minTriadAngle_)};
    const attdet_inputs inputs{
        modeCommand_,         toFlight(strAttitude_), strValid_ ? 1 : 0,
        toFlight(magField_),  magValid_ ? 1 : 0,      toFlight(magReference_),
        toFlight(sunVector_), sunValid_ ? 1 : 0,      toFlight(sunReference_),
        toFlight(rate_),      rateValid_ ? 1 : 0,     toFlight(dt)};
    attdet_state state{toFlight(qinit_)};
    attdet_outputs outputs{};
    attdet_step(&params, &inputs, &state, &outputs);
    qinit_ = toEigen(state.q_init);
    attitude_ = toEigen(outputs.attitude_j);
    valid_ = outputs.valid != 0;
    mode_ = outputs.mode;
}

}  // namespace leme::models
