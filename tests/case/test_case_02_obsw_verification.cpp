// Case study 2 (thesis 6.4.3, Figs 6.18-6.20): verifying the on-board FDIR rules by steering,
// replayed from scenarios/case-studies/02-obsw-verification/obsw-verification.journal: the beta
// rule firing with no failure injected, traced to the CSS 3/7 inversion and corrected live, then
// tests T1 (Sun angle), T2 (solar array orientation) and T3 (attitude). T4 is Table 6.4,
// checked by tests/models/obc/test_table_6_4.cpp on scenarios/fdir.
// The FDIR (thesis 6.4.1) counts an error per 1 Hz check, up on an error and down on a good
// check; a fault is confirmed at the persistence (10) and cleared back at 0.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "tests/case/case_journal.h"
#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kFolder = "scenarios/case-studies/02-obsw-verification";
const char* const kFaults[] = {
    "FDIR.FDIR_Y_PointingFault", "FDIR.FDIR_Y_SAG1Fault", "FDIR.FDIR_Y_SAG2Fault",
    "FDIR.FDIR_Y_BetaFault",     "FDIR.FDIR_Y_STRFault",  "FDIR.FDIR_Y_MGMFault",
    "FDIR.FDIR_Y_GyroFault",     "FDIR.FDIR_Y_CSSFault",  "FDIR.FDIR_Y_AttDetFault"};

std::unique_ptr<Simulator> replay() {
    auto sim = loadScenarioFolder(kFolder);
    EXPECT_TRUE(sim);
    if (!sim) return sim;
    EXPECT_TRUE(case_test::scheduleJournalFile(*sim, kFolder + "/obsw-verification.journal"));
    return sim;
}

bool on(const Simulator& sim, const std::string& path) { return value(sim, path) != 0.0; }

double betaLimit(const Simulator& sim) { return value(sim, "FDIR.FDIR_P_BetaLimit"); }

// Runs second by second (half a second after each FDIR check) and returns the largest count.
double largestCountUntil(Simulator& sim, const std::string& count, int from, int until) {
    double largest = 0;
    for (int t = from; t <= until; ++t) {
        EXPECT_TRUE(sim.run(seconds(t + 0.5)));
        largest = std::max(largest, value(sim, count));
    }
    return largest;
}

}  // namespace

// Thesis 6.4.3.1: "as soon as the FDIR component is enabled, these rules are triggered without
// any failure injected"; the cause, "an inversion in the connection between the two solar
// sensors and the Sun determination OBSW", is corrected "during the execution of the scenario".
// Here the nominal flight is quiet once the first slew to nadir has converged, until the +Z
// sensors CSS3 and CSS7 light up (about 1232 s): then the swapped pair tilts the determined Sun
// past the 30 deg beta limit. Rewired at 1300 s, the beta drops under the limit at once and the
// fault clears after ten good checks.
TEST(CaseStudy02, BetaRuleFiresFromTheCss37InversionAndClearsWhenItIsCorrected) {
    auto sim = replay();
    ASSERT_TRUE(sim);
    // Quiet until the beta counter first counts; then the swapped pair is what it reads. (When
    // that happens depends on the Earth's albedo on CSS3 and CSS7: about 1232 s.)
    int firstBetaError = 0;
    for (int t = 200; t < 1300 && firstBetaError == 0; ++t) {
        ASSERT_TRUE(sim->run(seconds(t + 0.5)));
        if (value(*sim, "FDIR.FDIR_Y_BetaErrorCount") > 0) {
            firstBetaError = t;
            break;
        }
        for (const char* fault : kFaults) ASSERT_FALSE(on(*sim, fault)) << fault << " at " << t;
    }
    ASSERT_GT(firstBetaError, 0) << "no beta error before the correction";
    EXPECT_GT(std::abs(value(*sim, "SunDet.SunDet_U_Currents", 2) -
                       value(*sim, "SunDet.SunDet_U_Currents", 6)),
              0.01)
        << "the swap matters when the rule first errs";
    EXPECT_LT(firstBetaError, 1289) << "ten checks before the correction";
    ASSERT_TRUE(sim->run(seconds(1299.5)));
    EXPECT_TRUE(on(*sim, "FDIR.FDIR_Y_BetaFault"));
    EXPECT_GT(value(*sim, "FDIR.FDIR_Y_BetaAngle"), betaLimit(*sim));
    // the inversion is what the Sun determination reads, and it is not a no-op here
    const double css3 = value(*sim, "CSSAsbShadow.CSS_Y_Currents", 2);
    const double css7 = value(*sim, "CSSAsbShadow.CSS_Y_Currents", 6);
    EXPECT_EQ(value(*sim, "SunDet.SunDet_U_Currents", 2), css7);
    EXPECT_EQ(value(*sim, "SunDet.SunDet_U_Currents", 6), css3);
    EXPECT_GT(std::abs(css3 - css7), 0.01);
    for (const char* fault : kFaults) {
        if (std::string(fault) != "FDIR.FDIR_Y_BetaFault") {
            EXPECT_FALSE(on(*sim, fault)) << fault;
        }
    }

    ASSERT_TRUE(sim->run(seconds(1300.5)));
    for (std::size_t i = 0; i < 8; ++i) {
        EXPECT_EQ(value(*sim, "SunDet.SunDet_U_Currents", i),
                  value(*sim, "CSSAsbShadow.CSS_Y_Currents", i))
            << i;
    }
    EXPECT_LT(value(*sim, "FDIR.FDIR_Y_BetaAngle"), betaLimit(*sim));
    ASSERT_TRUE(sim->run(seconds(1310.5)));
    EXPECT_FALSE(on(*sim, "FDIR.FDIR_Y_BetaFault"));
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_BetaErrorCount"), 0.0);
}

// T1 (6.4.3.2): the Sun steered 45 deg out of the orbital plane raises the beta fault after ten
// checks and the fault clears ten checks after the Sun is released; injections of 4 s at a time
// make the counter oscillate without ever reaching the persistence: no fault.
TEST(CaseStudy02, T1SustainedSunAngleErrorRaisesTheFaultAndIntermittentOnesDoNot) {
    auto sim = replay();
    ASSERT_TRUE(sim);
    ASSERT_TRUE(sim->run(seconds(1329.5)));
    ASSERT_FALSE(on(*sim, "FDIR.FDIR_Y_BetaFault"));
    ASSERT_TRUE(sim->run(seconds(1338.5)));
    EXPECT_FALSE(on(*sim, "FDIR.FDIR_Y_BetaFault")) << "nine erring checks: 1330..1338 s";
    EXPECT_GT(value(*sim, "FDIR.FDIR_Y_BetaAngle"), betaLimit(*sim));
    ASSERT_TRUE(sim->run(seconds(1345.5)));
    EXPECT_TRUE(on(*sim, "FDIR.FDIR_Y_BetaFault"));
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_BetaErrorCount"), value(*sim, "FDIR.FDIR_P_Persistence"));
    // released at 1360 s: down one a check from 10
    ASSERT_TRUE(sim->run(seconds(1365.5)));
    EXPECT_TRUE(on(*sim, "FDIR.FDIR_Y_BetaFault"));
    EXPECT_LT(value(*sim, "FDIR.FDIR_Y_BetaAngle"), betaLimit(*sim));
    ASSERT_TRUE(sim->run(seconds(1375.5)));
    EXPECT_FALSE(on(*sim, "FDIR.FDIR_Y_BetaFault"));

    const double largest = largestCountUntil(*sim, "FDIR.FDIR_Y_BetaErrorCount", 1376, 1430);
    EXPECT_GE(largest, 3) << "each burst is counted";
    EXPECT_LT(largest, value(*sim, "FDIR.FDIR_P_Persistence"));
    EXPECT_FALSE(on(*sim, "FDIR.FDIR_Y_BetaFault"));
}

// T2 (6.4.3.3): the +Y wing forced away from its command (to 0 deg, the command being near
// 200 deg): its fault after ten checks, the -Y wing's never; released, the fault clears.
TEST(CaseStudy02, T2ForcedWingRaisesTheSagFault) {
    auto sim = replay();
    ASSERT_TRUE(sim);
    ASSERT_TRUE(sim->run(seconds(1439.5)));
    ASSERT_FALSE(on(*sim, "FDIR.FDIR_Y_SAG1Fault"));
    EXPECT_GT(
        std::abs(std::remainder(value(*sim, "BaptaController.Bapta_Y_CommandedAngle"), 2 * kPi)),
        value(*sim, "FDIR.FDIR_P_SagAngleLimit"));
    ASSERT_TRUE(sim->run(seconds(1455.5)));
    EXPECT_TRUE(on(*sim, "FDIR.FDIR_Y_SAG1Fault"));
    EXPECT_FALSE(on(*sim, "FDIR.FDIR_Y_SAG2Fault"));
    ASSERT_TRUE(sim->run(seconds(1495.5)));
    EXPECT_FALSE(on(*sim, "FDIR.FDIR_Y_SAG1Fault"));
    EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_SAG1ErrorCount"), 0.0);
}

// T3 (6.4.3.4): a perturbation torque of 15 N m holds the attitude T/Kp = 0.15 rad (8.6 deg)
// off, over the 5 deg limit, and raises the pointing fault; the controller's torque inhibited
// lets a 1 N m perturbation drift it away; the attitude set directly (with the controller held
// off while it stands) does the same. Each clears once the controller has the attitude back.
TEST(CaseStudy02, T3AttitudeErrorsRaiseThePointingFault) {
    auto sim = replay();
    ASSERT_TRUE(sim);
    const std::string fault = "FDIR.FDIR_Y_PointingFault";
    ASSERT_TRUE(sim->run(seconds(1519.5)));
    ASSERT_FALSE(on(*sim, fault));
    ASSERT_TRUE(sim->run(seconds(1555.5)));
    EXPECT_TRUE(on(*sim, fault));
    // the PD law's steady state under a constant torque
    EXPECT_NEAR(value(*sim, "Controller.Ctrl_Y_PointingError"),
                15.0 / value(*sim, "Controller.Ctrl_P_Kp"), 0.003);
    ASSERT_TRUE(sim->run(seconds(1590.5)));
    EXPECT_FALSE(on(*sim, fault));

    ASSERT_TRUE(sim->run(seconds(1599.5)));
    ASSERT_FALSE(on(*sim, fault));
    ASSERT_TRUE(sim->run(seconds(1635.5)));
    EXPECT_TRUE(on(*sim, fault)) << "controller inhibited";
    ASSERT_TRUE(sim->run(seconds(1695.5)));
    EXPECT_FALSE(on(*sim, fault));

    ASSERT_TRUE(sim->run(seconds(1699.5)));
    ASSERT_FALSE(on(*sim, fault));
    ASSERT_TRUE(sim->run(seconds(1715.5)));
    EXPECT_TRUE(on(*sim, fault)) << "attitude set directly";
    ASSERT_TRUE(sim->run(seconds(1760.5)));
    EXPECT_FALSE(on(*sim, fault));
    EXPECT_LT(value(*sim, "Controller.Ctrl_Y_PointingError"), 0.1 * kPi / 180);
}

}  // namespace leme
