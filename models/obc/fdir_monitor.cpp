#include "models/obc/fdir_monitor.h"

#include <string>
#include <tuple>

#include "kernel/time_keeper.h"
#include "models/obc/flight/attitude_determination.h"
#include "models/obc/flight/fdir.h"
#include "models/obc/flight/flight_math.h"
#include "models/obc/flight_bridge.h"

namespace leme::models {

namespace {
const std::vector<std::string> kControllerModes = {"Standby", "SunPointing", "Nominal", "Inertial"};
const std::vector<std::string> kAttDetModes = {"NONE", "STR", "TRIAD", "GYRO"};

fdir_counter toCounter(std::int32_t count, bool fault) { return {count, fault ? 1 : 0}; }
}  // namespace

void FdirMonitor::publishRule(Publisher& p, const std::string& name, Rule& rule,
                              const std::string& what, std::vector<std::string> checked) {
    p.field("FDIR_Y_" + name + "ErrorCount", rule.count,
            {.description = "error events counted (up on error, down on a good check): " + what,
             .kind = FieldKind::Output,
             .min = 0,
             .state = true});
    p.field("FDIR_Y_" + name + "Fault", rule.fault,
            {.description =
                 "fault confirmed (count reached the persistence, not yet back to 0): " + what,
             .kind = FieldKind::Output,
             .state = true});
    // A rule's count and flag are one counter, stepped from its own memory by the check.
    checked.push_back("FDIR_P_Persistence");
    p.dependsOn("FDIR_Y_" + name + "ErrorCount", checked);
    p.dependsOn("FDIR_Y_" + name + "Fault", checked);
}

void FdirMonitor::publish(Publisher& p) {
    p.enumeration("FDIR_U_ControllerMode", controllerMode_,
                  {.description = "controller mode (Ctrl_Y_Mode)",
                   .kind = FieldKind::Input,
                   .enumNames = kControllerModes});
    p.field(
        "FDIR_U_ControllerActive", controllerActive_,
        {.description = "the controller has a target (Ctrl_Y_Active)", .kind = FieldKind::Input});
    p.field("FDIR_U_PointingError", pointingError_,
            {.unit = "rad",
             .description = "angle to the target attitude (Ctrl_Y_PointingError)",
             .kind = FieldKind::Input});
    p.field("FDIR_U_SagCommandedAngle", sagCommandedAngle_,
            {.unit = "rad",
             .description = "commanded wing angle (Bapta_Y_CommandedAngle)",
             .kind = FieldKind::Input});
    p.field("FDIR_U_SAG1Angle", sag1Angle_,
            {.unit = "rad",
             .description = "measured SAG1 angle (SAG1.SAG_Y_Angle)",
             .kind = FieldKind::Input});
    p.field("FDIR_U_SAG2Angle", sag2Angle_,
            {.unit = "rad",
             .description = "measured SAG2 angle (SAG2.SAG_Y_Angle)",
             .kind = FieldKind::Input});
    p.field("FDIR_U_SunVector_B", sunVector_,
            {.description = "determined Sun, body frame (SunDet_Y_SunVector_B)",
             .kind = FieldKind::Input});
    p.field("FDIR_U_SunValid", sunValid_,
            {.description = "the Sun vector is this cycle's (SunDet_Y_Valid)",
             .kind = FieldKind::Input});
    p.field("FDIR_U_StrValid", strValid_,
            {.description = "star tracker health (STR_Y_Valid)", .kind = FieldKind::Input});
    p.field("FDIR_U_MgmValid", mgmValid_,
            {.description = "magnetometer health (MGM_Y_Valid)", .kind = FieldKind::Input});
    p.field("FDIR_U_GyroValid", gyroValid_,
            {.description = "gyro health (Gyro_Y_Valid)", .kind = FieldKind::Input});
    p.field("FDIR_U_CssValid", cssValid_,
            {.description = "Sun sensor assembly health (CSSAsbShadow.CSS_Y_Valid)",
             .kind = FieldKind::Input});
    p.field("FDIR_U_Eclipse", eclipse_,
            {.description = "spacecraft in the umbra: no Sun for TRIAD (Eclipse_Y_Status)",
             .kind = FieldKind::Input});
    p.field("FDIR_U_Qinit", qinit_,
            {.description = "attitude determination's last valid quaternion (AttDet_Y_Qinit)",
             .kind = FieldKind::Input});
    p.field("FDIR_P_Persistence", persistence_,
            {.description = "checks in a row (1 Hz) that raise a fault, and that clear it",
             .kind = FieldKind::Parameter,
             .min = 1,
             .max = 100000});
    p.field("FDIR_P_PointingErrorLimit", pointingErrorLimit_,
            {.unit = "rad",
             .description = "pointing error above which a check counts an error",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 3.141592653589793});
    p.field("FDIR_P_SagAngleLimit", sagAngleLimit_,
            {.unit = "rad",
             .description = "measured wing angle off where a healthy drive would be "
                            "(FDIR_Y_SAGnExpected, the command once reached) above which a "
                            "check errs",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 3.141592653589793});
    p.field("FDIR_P_SagRate", sagRate_,
            {.unit = "rad/s",
             .description = "the drive's turn rate (SAG_P_MaxRate) the expected wing angles "
                            "follow: a slew towards the command this fast is no error",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 10.0});
    p.field("FDIR_P_BetaLimit", betaLimit_,
            {.unit = "rad",
             .description = "largest beta angle (determined Sun to the wings' XZ plane) expected "
                            "in nominal mode",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.5707963267948966});
    publishRule(p, "Pointing", pointing_, "pointing error over its limit",
                {"FDIR_U_ControllerMode", "FDIR_U_ControllerActive", "FDIR_U_PointingError",
                 "FDIR_P_PointingErrorLimit"});
    for (const auto& [wing, rule, expected] :
         {std::tuple{std::string("SAG1"), &sag1_, &sag1Expected_},
          std::tuple{std::string("SAG2"), &sag2_, &sag2Expected_}}) {
        const std::string angle = "FDIR_U_" + wing + "Angle";
        const std::string expectedName = "FDIR_Y_" + wing + "Expected";
        p.field(expectedName, *expected,
                {.unit = "rad",
                 .description = wing + " angle a healthy drive would have reached: the angle "
                                       "measured at boot, turned towards the command at "
                                       "FDIR_P_SagRate each check (the command once reached)",
                 .kind = FieldKind::Output,
                 .min = 0.0,
                 .max = 6.283185307179586,
                 .state = true});
        // It turns from its own memory; the measured angle only breaks the tie of a command
        // opposite to it.
        p.dependsOn(expectedName,
                    {"FDIR_U_SagCommandedAngle", "FDIR_P_SagRate", "FDIR_P_SagAngleLimit", angle});
        publishRule(p, wing, *rule,
                    wing + " does not follow its command (measured angle off " + expectedName + ")",
                    {"FDIR_U_SagCommandedAngle", angle, "FDIR_P_SagAngleLimit", "FDIR_P_SagRate"});
        // The check reads the expected angle as readers see it, so forcing it counts an error
        // at the next check; the flag follows the count only after the persistence.
        p.dependsOn("FDIR_Y_" + wing + "ErrorCount", {expectedName});
    }
    const std::vector<std::string> beta = {"FDIR_U_ControllerMode", "FDIR_U_SunVector_B",
                                           "FDIR_U_SunValid"};
    auto betaRule = beta;
    betaRule.push_back("FDIR_P_BetaLimit");
    publishRule(p, "Beta", beta_, "beta angle over its limit in nominal mode", betaRule);
    publishRule(p, "STR", str_, "star tracker invalid", {"FDIR_U_StrValid"});
    publishRule(p, "MGM", mgm_, "magnetometer invalid", {"FDIR_U_MgmValid"});
    publishRule(p, "Gyro", gyro_, "gyro invalid", {"FDIR_U_GyroValid"});
    publishRule(p, "CSS", css_, "Sun sensor assembly invalid", {"FDIR_U_CssValid"});
    p.field("FDIR_Y_BetaAngle", betaAngle_,
            {.unit = "rad",
             .description = "last beta angle checked (nominal mode, Sun determined)",
             .kind = FieldKind::Output,
             .min = 0.0,
             .max = 1.5707963267948966});
    p.enumeration("FDIR_Y_AttDetMode", attDetMode_,
                  {.description = "attitude determination mode the fault tree allows "
                                  "(to AttDet_U_ModeCommand)",
                   .kind = FieldKind::Output,
                   .enumNames = kAttDetModes});
    p.field("FDIR_Y_AttDetFault", attDetFault_,
            {.description = "top event of the fault tree: no determination possible",
             .kind = FieldKind::Output});
    p.dependsOn("FDIR_Y_BetaAngle", beta);
    // The fault tree reads the equipment faults readers see, so forcing one moves the mode.
    p.dependsOn("FDIR_Y_AttDetMode", {"FDIR_Y_STRFault", "FDIR_Y_MGMFault", "FDIR_Y_CSSFault",
                                      "FDIR_Y_GyroFault", "FDIR_U_Eclipse", "FDIR_U_Qinit"});
    p.dependsOn("FDIR_Y_AttDetFault", {"FDIR_Y_AttDetMode"});
    p.entryPoint(
        "Step", [this] { step(); }, "run the FDIR checks once");
}

void FdirMonitor::initialise() {
    // Health as it stands, without waiting for a persistence: the software boots with the
    // equipment it finds, and the wings where they are.
    selectAttDetMode();
    lastCheck_ = time().simulationTime();
    sag1Expected_ = static_cast<double>(flight_wrap_two_pi(toFlight(sag1Angle_)));
    sag2Expected_ = static_cast<double>(flight_wrap_two_pi(toFlight(sag2Angle_)));
}

void FdirMonitor::selectAttDetMode() {
    attDetMode_ = fdir_select_attdet_mode(
        !effective(str_.fault), !effective(mgm_.fault), !eclipse_ && !effective(css_.fault),
        flight_quat_is_valid(toFlight(qinit_)), !effective(gyro_.fault));
    attDetFault_ = effective(attDetMode_) == ATTDET_MODE_NONE;
}

void FdirMonitor::step() {
    const Nanoseconds now = time().simulationTime();
    const double elapsed = nanosecondsToSeconds(now - lastCheck_);
    lastCheck_ = now;
    const fdir_params params{persistence_, toFlight(pointingErrorLimit_), toFlight(sagAngleLimit_),
                             toFlight(betaLimit_), toFlight(sagRate_)};
    const fdir_inputs inputs{controllerMode_,          controllerActive_ ? 1 : 0,
                             toFlight(pointingError_), toFlight(sagCommandedAngle_),
                             toFlight(sag1Angle_),     toFlight(sag2Angle_),
                             toFlight(sunVector_),     sunValid_ ? 1 : 0,
                             strValid_ ? 1 : 0,        mgmValid_ ? 1 : 0,
                             gyroValid_ ? 1 : 0,       cssValid_ ? 1 : 0,
                             eclipse_ ? 1 : 0,         toFlight(qinit_),
                             toFlight(elapsed)};
    Rule* rules[] = {&pointing_, &sag1_, &sag2_, &beta_, &str_, &mgm_, &gyro_, &css_};
    fdir_state state{};
    fdir_counter* counters[] = {&state.pointing, &state.sag1, &state.sag2, &state.beta,
                                &state.str,      &state.mgm,  &state.gyro, &state.css};
    for (std::size_t i = 0; i < std::size(rules); ++i) {
        *counters[i] = toCounter(rules[i]->count, rules[i]->fault);
    }
    // The expected wing angles turn from the FDIR's memory; the checks read them as readers
    // see them (a forced one is where the FDIR believes the wing should be).
    state.sag1_expected = toFlight(sag1Expected_);
    state.sag2_expected = toFlight(sag2Expected_);
    fdir_sag_follow(&params, &inputs, &state);
    sag1Expected_ = static_cast<double>(state.sag1_expected);
    sag2Expected_ = static_cast<double>(state.sag2_expected);
    state.sag1_expected = toFlight(effective(sag1Expected_));
    state.sag2_expected = toFlight(effective(sag2Expected_));
    fdir_outputs outputs{toFlight(betaAngle_), attDetMode_, attDetFault_ ? 1 : 0};
    fdir_step(&params, &inputs, &state, &outputs);
    for (std::size_t i = 0; i < std::size(rules); ++i) {
        rules[i]->count = counters[i]->count;
        rules[i]->fault = counters[i]->fault != 0;
    }
    betaAngle_ = static_cast<double>(outputs.beta_angle);
    // The flight core's fault tree again, on the faults as readers see them: the same mode
    // when none is forced.
    selectAttDetMode();
}

}  // namespace leme::models
