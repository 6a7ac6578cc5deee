// The solar array FDIR rule (thesis 6.4.1, T2 of 6.4.3.3): a SAG fault is "the wing does not
// follow its command". The FDIR keeps the angle a healthy drive would have reached (from the
// angle measured at boot, towards the command at FDIR_P_SagRate) and errs when the measured wing
// is more than FDIR_P_SagAngleLimit from it. So the baseline's first slew, from 0 deg to the
// first command at the drive's 1 deg/s, and the slew after an eclipse raise nothing (issue 22),
// while a stuck drive or a forced wing angle still raises the fault after the persistence.

#include <gtest/gtest.h>

#include "models/obc/flight/fdir.h"
#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// Every second up to `until`: no SAG error counted, so no fault either.
void expectNoSagErrorUntil(Simulator& sim, int from, int until) {
    for (int t = from; t <= until; ++t) {
        ASSERT_TRUE(sim.run(seconds(t)));
        ASSERT_EQ(value(sim, "FDIR.FDIR_Y_SAG1ErrorCount"), 0.0) << "t = " << t << " s";
        ASSERT_EQ(value(sim, "FDIR.FDIR_Y_SAG2ErrorCount"), 0.0) << "t = " << t << " s";
        ASSERT_EQ(value(sim, "FDIR.FDIR_Y_SAG1Fault"), 0.0) << "t = " << t << " s";
        ASSERT_EQ(value(sim, "FDIR.FDIR_Y_SAG2Fault"), 0.0) << "t = " << t << " s";
    }
}

fdir_params params() { return fdir_params{10, 0.1, 5 * kDegree, 0.5, 1 * kDegree}; }

// Healthy other rules: equipment valid, a valid q_init.
fdir_inputs healthy() {
    fdir_inputs in{};
    in.str_valid = in.mgm_valid = in.gyro_valid = in.css_valid = 1;
    in.q_init = {0, 0, 0, 1};
    in.elapsed = 1;
    return in;
}

}  // namespace

TEST(SagFdir, NominalBaselineRaisesNoSagFaultWhileTheWingsSlewToTheirFirstCommand) {
    auto sim = loadScenarioFolder("scenarios/baseline");
    ASSERT_TRUE(sim);
    expectNoSagErrorUntil(*sim, 0, 100);
    // It was a real slew: the command is far from the wings' 0 deg start and they reach it
    // (at about 106 s) at the drive's rate, which the expected angle follows.
    expectNoSagErrorUntil(*sim, 101, 120);
    const double commanded = value(*sim, "BaptaController.Bapta_Y_CommandedAngle");
    EXPECT_GT(commanded, 90 * kDegree);
    EXPECT_NEAR(value(*sim, "SAG1.SAG_Y_Angle"), commanded, 1 * kDegree);
    EXPECT_NEAR(value(*sim, "FDIR.FDIR_Y_SAG1Expected"), commanded, 1 * kDegree);
}

// After the umbra the Sun is determined again and the command jumps by about 100 deg: the
// wings slew again within their rate, which is no fault either.
TEST(SagFdir, SlewAfterTheEclipseRaisesNoSagFault) {
    auto sim = loadScenarioFolder("scenarios/baseline");
    ASSERT_TRUE(sim);
    coarseAlbedo(*sim);
    ASSERT_TRUE(sim->run(seconds(3000)));
    ASSERT_NE(value(*sim, "Eclipse.Eclipse_Y_Status"), 0.0) << "3000 s should be in the umbra";
    const double held = value(*sim, "BaptaController.Bapta_Y_CommandedAngle");
    expectNoSagErrorUntil(*sim, 3000, 4200);
    EXPECT_EQ(value(*sim, "Eclipse.Eclipse_Y_Status"), 0.0);
    const double after = value(*sim, "BaptaController.Bapta_Y_CommandedAngle");
    EXPECT_GT(std::abs(std::remainder(after - held, 2 * 3.14159265358979323846)), 30 * kDegree);
    EXPECT_NEAR(value(*sim, "SAG1.SAG_Y_Angle"), after, 1 * kDegree);
}

// A stuck drive (rate 0): the wing stays at 0 deg while the command moves away; the expected
// angle turns at 1 deg/s, leaves the wing by more than 5 deg after 5 s, and ten checks later
// the fault is confirmed. The other wing is healthy.
TEST(SagFdir, StuckWingRaisesItsFault) {
    auto sim = loadScenarioFolder("scenarios/baseline");
    ASSERT_TRUE(sim);
    setField(*sim, "SAG1.SAG_P_MaxRate", "0");
    ASSERT_TRUE(sim->run(seconds(30)));
    EXPECT_EQ(value(*sim, "SAG1.SAG_Y_Angle"), 0.0);
    EXPECT_NE(value(*sim, "FDIR.FDIR_Y_SAG1Fault"), 0.0);
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_SAG1ErrorCount"), 10.0);
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_SAG2Fault"), 0.0);
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_SAG2ErrorCount"), 0.0);
}

// Thesis T2: forcing the wing's orientation simulates a failed drive; the fault is confirmed
// after ten checks and clears ten checks after the force is removed.
TEST(SagFdir, ForcedWingAngleRaisesTheFaultAndUnforcingClearsIt) {
    auto sim = loadScenarioFolder("scenarios/baseline");
    ASSERT_TRUE(sim);
    coarseAlbedo(*sim);
    ASSERT_TRUE(sim->run(seconds(200)));
    ASSERT_EQ(value(*sim, "FDIR.FDIR_Y_SAG1Fault"), 0.0);
    const double commanded = value(*sim, "BaptaController.Bapta_Y_CommandedAngle");
    forceField(*sim, "SAG1.SAG_Y_Angle", formatDouble(commanded + 45 * kDegree));
    ASSERT_TRUE(sim->run(seconds(208.5)));
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_SAG1Fault"), 0.0);  // nine erring checks: 201..209 s
    ASSERT_TRUE(sim->run(seconds(210.5)));
    EXPECT_NE(value(*sim, "FDIR.FDIR_Y_SAG1Fault"), 0.0);
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_SAG2Fault"), 0.0);
    unforceField(*sim, "SAG1.SAG_Y_Angle");  // the wing kept following underneath
    ASSERT_TRUE(sim->run(seconds(230.5)));
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_SAG1Fault"), 0.0);
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_SAG1ErrorCount"), 0.0);
}

// The flight core alone: a wing that turns at the rate towards a command 90 deg away is
// healthy; one at half the rate falls behind and errs; a command nearly opposite the wing is
// followed the way the wing turns.
TEST(SagFdir, FlightCoreFollowsTheCommandAtTheDriveRate) {
    const fdir_params p = params();
    for (const double wingRate : {1.0, 0.5, 0.0}) {
        fdir_state state;
        fdir_init(&state);
        fdir_inputs in = healthy();
        in.sag_commanded_angle = 90 * kDegree;
        fdir_outputs out{};
        int firstError = 0;
        for (int k = 1; k <= 120; ++k) {
            const double wing = std::min(90.0, wingRate * k) * kDegree;
            in.sag1_angle = in.sag2_angle = wing;
            fdir_sag_follow(&p, &in, &state);
            fdir_step(&p, &in, &state, &out);
            if (firstError == 0 && state.sag1.count > 0) firstError = k;
        }
        EXPECT_NEAR(state.sag1_expected, 90 * kDegree, 1e-12) << wingRate;
        if (wingRate == 1.0) {
            EXPECT_EQ(firstError, 0);
            EXPECT_FALSE(state.sag1.fault);
        } else {
            // more than 5 deg behind from the 11th check (half rate) or the 6th (stuck) on
            EXPECT_EQ(firstError, wingRate == 0.5 ? 11 : 6) << wingRate;
            EXPECT_TRUE(state.sag1.fault) << wingRate;
            EXPECT_EQ(state.sag1.count, 10) << wingRate;
        }
    }
    // Opposite command: the expected angle starts 0.5 deg ahead of the wing, whose shortest way
    // to 180.2 deg is negative; the expected angle's own shortest way would be positive.
    fdir_state state;
    fdir_init(&state);
    state.sag1_expected = 0.5 * kDegree;
    fdir_inputs in = healthy();
    in.sag_commanded_angle = 180.2 * kDegree;
    in.sag1_angle = 0;
    fdir_sag_follow(&p, &in, &state);
    EXPECT_NEAR(state.sag1_expected, 2 * 3.14159265358979323846 - 0.5 * kDegree, 1e-12);
    // the rate times the time since the last check bounds the turn; none without time
    in.elapsed = 0;
    const double held = state.sag1_expected;
    fdir_sag_follow(&p, &in, &state);
    EXPECT_EQ(state.sag1_expected, held);
}

}  // namespace leme
