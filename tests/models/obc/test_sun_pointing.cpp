// Sun pointing (thesis 6.6, 6.7) on scenarios/case-studies/04-sun-pointing: determination accuracy,
// convergence from random attitudes, the torque limit, and the loss and recovery of two sensors
// (6.7.3).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <sstream>

#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

namespace {

std::unique_ptr<Simulator> sunPointingFrom(const Eigen::Quaterniond& attitude, double limit) {
    auto sim = loadScenarioFolder("scenarios/case-studies/04-sun-pointing");
    if (!sim) return sim;
    noAlbedo(*sim);
    std::ostringstream q;
    q.precision(17);
    q << "[" << attitude.x() << "," << attitude.y() << "," << attitude.z() << "," << attitude.w()
      << "]";
    setField(*sim, "SCDynamics.SCDyn_Y_Attitude_J", q.str());
    setField(*sim, "Controller.Ctrl_P_TorqueLimit", std::to_string(limit));
    setField(*sim, "Controller.Ctrl_P_Mode", "SunPointing");
    return sim;
}

// Seconds until the Sun pointing error stays under `limit_deg` to the end of `horizon`, or a
// negative number when it never settles.
double settlingTime(Simulator& sim, double limitDeg, double horizon) {
    double settled = -1.0;
    const auto id = sim.addInstantObserver([&](Nanoseconds t) {
        const bool inside = degrees(value(sim, "Monitor.Mon_Y_SunPointingError")) < limitDeg;
        if (!inside)
            settled = -1.0;
        else if (settled < 0)
            settled = static_cast<double>(t) * 1e-9;
    });
    EXPECT_TRUE(sim.run(seconds(horizon)));
    sim.removeInstantObserver(id);
    return settled;
}

Eigen::Quaterniond randomAttitude(std::mt19937& random) {
    std::normal_distribution<double> gauss;
    Eigen::Vector4d v(gauss(random), gauss(random), gauss(random), gauss(random));
    v.normalize();
    return {v[3], v[0], v[1], v[2]};
}

}  // namespace

// With four or more lit sensors and no albedo the cosine law is exact: the least squares error
// stays under 0.5 deg through a whole manoeuvre.
TEST(SunPointing, DeterminationErrorIsSmallWithFourOrMoreSensors) {
    auto sim =
        sunPointingFrom(Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ())), 0);
    ASSERT_TRUE(sim);
    int checked = 0;
    double worst = 0.0;
    sim->addInstantObserver([&](Nanoseconds) {
        if (value(*sim, "SunDet.SunDet_Y_SensorsUsed") >= 4) {
            ++checked;
            worst = std::max(worst, degrees(value(*sim, "Monitor.Mon_Y_SunDetError")));
        }
    });
    ASSERT_TRUE(sim->run(seconds(60)));
    EXPECT_GT(checked, 100);
    EXPECT_LT(worst, 0.5);
}

// From 20 random attitudes (seeded), unlimited torque, +X reaches the Sun within 1 deg in 120 s.
TEST(SunPointing, ConvergesFromRandomAttitudes) {
    std::mt19937 random(2014);
    for (int i = 0; i < 20; ++i) {
        const Eigen::Quaterniond start = randomAttitude(random);
        auto sim = sunPointingFrom(start, 0);
        ASSERT_TRUE(sim);
        const double t = settlingTime(*sim, 1.0, 120.0);
        EXPECT_GE(t, 0.0) << "attitude " << i << ": " << start.coeffs().transpose();
    }
}

// Thesis 6.6.4: a 5 N m limit on the torque norm makes the same manoeuvre slower.
TEST(SunPointing, TorqueLimitMakesConvergenceSlower) {
    const Eigen::Quaterniond start(Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()));
    auto unlimited = sunPointingFrom(start, 0);
    auto limited = sunPointingFrom(start, 5);
    ASSERT_TRUE(unlimited && limited);
    const double fast = settlingTime(*unlimited, 1.0, 200.0);
    const double slow = settlingTime(*limited, 1.0, 200.0);
    ASSERT_GE(fast, 0.0);
    EXPECT_TRUE(slow < 0 || slow > fast + 10.0) << fast << " vs " << slow;
}

// Thesis 6.7.3: failing two of the lit sensors loses the pointing; restoring them recovers it.
TEST(SunPointing, TwoFailedSensorsLoseAccuracyAndRecover) {
    auto sim = sunPointingFrom(Eigen::Quaterniond::Identity(), 0);
    ASSERT_TRUE(sim);
    ASSERT_GE(settlingTime(*sim, 1.0, 60.0), 0.0);
    forceField(*sim, "CSSAsbShadow/CSS1.CSS_P_Failed", "true");
    forceField(*sim, "CSSAsbShadow/CSS2.CSS_P_Failed", "true");
    double worst = 0.0;
    const auto id = sim->addInstantObserver([&](Nanoseconds) {
        worst = std::max(worst, degrees(value(*sim, "Monitor.Mon_Y_SunPointingError")));
    });
    ASSERT_TRUE(sim->run(seconds(120)));
    sim->removeInstantObserver(id);
    EXPECT_GT(worst, 5.0);
    unforceField(*sim, "CSSAsbShadow/CSS1.CSS_P_Failed");
    unforceField(*sim, "CSSAsbShadow/CSS2.CSS_P_Failed");
    EXPECT_GE(settlingTime(*sim, 1.0, 240.0), 0.0);
    EXPECT_LT(degrees(value(*sim, "Monitor.Mon_Y_SunPointingError")), 1.0);
}

}  // namespace leme
