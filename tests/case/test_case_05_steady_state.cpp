// Case study 5 (thesis 6.7, Figs 6.38-6.40): the Sun-pointing steady state under steering,
// replayed from scenarios/case-studies/05-steady-state/steady-state.journal: an albedo vector of
// 100 W/m^2 (three directions, then removed), perturbation torques below 2 N m, and one then
// two failed Sun sensors with their recovery. The thesis's figures are curves, so the checks
// are their stated findings: a bias while the albedo is in and none after; the error under 2 deg
// for torques under 2 N m, at the PD law's T / Kp; one failure tolerated, two not, recovery.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/case/case_journal.h"
#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
const std::string kFolder = "scenarios/case-studies/05-steady-state";

// Body +X to the true Sun, the pointing the thesis plots.
double pointingDeg(const Simulator& sim) {
    return value(sim, "Monitor.Mon_Y_SunPointingError") / kDegree;
}

std::unique_ptr<Simulator> replay() {
    auto sim = loadScenarioFolder(kFolder);
    EXPECT_TRUE(sim);
    if (!sim) return sim;
    EXPECT_TRUE(case_test::scheduleJournalFile(*sim, kFolder + "/steady-state.journal"));
    return sim;
}

// The largest pointing error over [from, until], sampled every second.
double largestPointingDeg(Simulator& sim, double from, double until) {
    double largest = 0;
    for (double t = from; t <= until; t += 1) {
        EXPECT_TRUE(sim.run(seconds(t)));
        largest = std::max(largest, pointingDeg(sim));
    }
    return largest;
}

}  // namespace

TEST(CaseStudy05, SteadyStateUnderAlbedoTorqueAndSensorFailures) {
    auto sim = replay();
    ASSERT_TRUE(sim);
    // Settled before the first intervention, sunlit throughout.
    EXPECT_LT(largestPointingDeg(*sim, 300, 399), 0.01);
    EXPECT_EQ(value(*sim, "Eclipse.Eclipse_Y_Status"), 0.0);

    // Scene 1 (Fig 6.38): each albedo vector biases the determined Sun, and the controller
    // points at the biased Sun: the pointing error is the determination error. Removed, the
    // error "decreases near zero".
    for (const double settled : {540.0, 690.0, 840.0}) {
        ASSERT_TRUE(sim->run(seconds(settled)));
        EXPECT_GT(pointingDeg(*sim), 1.0) << settled;
        EXPECT_NEAR(pointingDeg(*sim), value(*sim, "Monitor.Mon_Y_SunDetError") / kDegree, 0.01)
            << settled;
    }
    ASSERT_TRUE(sim->run(seconds(990)));
    EXPECT_LT(pointingDeg(*sim), 0.01);

    // Scene 2 (Fig 6.39): a constant torque T across the Sun line is held by the PD law at
    // theta = T / Kp (Kp = 100 N m/rad: 1 N m gives 0.57 deg, 1.9 N m 1.09 deg), under the
    // thesis's 2 deg for every torque below 2 N m (2 N m would give 1.15 deg).
    const double kp = value(*sim, "Controller.Ctrl_P_Kp");
    ASSERT_TRUE(sim->run(seconds(1190)));
    EXPECT_NEAR(pointingDeg(*sim), 1.0 / kp / kDegree, 0.01);
    ASSERT_TRUE(sim->run(seconds(1340)));
    EXPECT_NEAR(pointingDeg(*sim), 1.9 / kp / kDegree, 0.01);
    EXPECT_LT(largestPointingDeg(*sim, 1341, 1499), 2.0) << "the torque turned from Z to -Y";
    EXPECT_NEAR(pointingDeg(*sim), 1.9 / kp / kDegree, 0.01);
    ASSERT_TRUE(sim->run(seconds(1690)));
    EXPECT_LT(pointingDeg(*sim), 0.01);

    // Scene 3 (Fig 6.40): with CSS1 failed the three other +X sensors still determine the Sun
    // exactly; with CSS2 failed too the two left cannot (their least-norm Sun lies 45 deg off)
    // and the pointing is lost; both back, it is recovered.
    EXPECT_LT(largestPointingDeg(*sim, 1701, 1899), 0.05);
    EXPECT_EQ(value(*sim, "SunDet.SunDet_Y_SensorsUsed"), 3.0);
    EXPECT_GT(largestPointingDeg(*sim, 1901, 2099), 30.0);
    ASSERT_TRUE(sim->run(seconds(2300)));
    EXPECT_LT(largestPointingDeg(*sim, 2300, 2400), 0.01);
    EXPECT_EQ(value(*sim, "SunDet.SunDet_Y_SensorsUsed"), 4.0);
}

}  // namespace leme
