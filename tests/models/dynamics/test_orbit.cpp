// SCDynamics' orbit: Kepler's equation, classical elements to the state vector against textbook
// examples, and two-body propagation (closure after one period, energy conservation).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "models/dynamics/kepler_orbit.h"
#include "models/dynamics/sc_dynamics.h"
#include "tests/models/dynamics/dynamics_rig.h"

namespace leme {

namespace {

using models::kEarthGravitationalParameter;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string text(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

// Mean anomaly from the true anomaly (Curtis eqs. 3.10a and 3.11), the inverse of the model's path.
double meanAnomalyFromTrue(double trueAnomaly, double e) {
    const double eccentric =
        2.0 * std::atan(std::sqrt((1.0 - e) / (1.0 + e)) * std::tan(trueAnomaly / 2));
    return eccentric - e * std::sin(eccentric);
}

struct OrbitRig : testing::DynamicsRig {
    explicit OrbitRig(const models::KeplerianElements& el, Nanoseconds period = 100'000'000) {
        add<models::SCDynamics>("SCDynamics");
        set("SCDynamics.SCDyn_P_SemiMajorAxis", text(el.semiMajorAxis));
        set("SCDynamics.SCDyn_P_Eccentricity", text(el.eccentricity));
        set("SCDynamics.SCDyn_P_Inclination", text(el.inclination));
        set("SCDynamics.SCDyn_P_RAAN", text(el.raan));
        set("SCDynamics.SCDyn_P_ArgPerigee", text(el.argumentOfPerigee));
        set("SCDynamics.SCDyn_P_MeanAnomaly", text(el.meanAnomaly));
        start({"SCDynamics.Step"}, period);
    }
    Eigen::Vector3d position() const { return vector("SCDynamics.SCDyn_Y_Position_J"); }
    Eigen::Vector3d velocity() const { return vector("SCDynamics.SCDyn_Y_Velocity_J"); }
};

}  // namespace

// Curtis, Orbital Mechanics for Engineering Students, Example 3.2: e = 0.37255, M = 3.6029 rad
// gives E = 3.4794 rad (four figures); the residual of M = E - e sin E is checked to 1e-12.
TEST(KeplerEquation, MatchesCurtisExample3_2AndConvergesTo1e12) {
    const double e = 0.37255;
    const double meanAnomaly = 3.6029;
    const double eccentric = models::solveKeplerEquation(meanAnomaly, e);
    EXPECT_NEAR(eccentric, 3.4794, 5e-5);
    EXPECT_NEAR(eccentric - e * std::sin(eccentric), meanAnomaly, 1e-12);
    for (double ecc : {0.0, 0.01, 0.3, 0.7, 0.9, 0.99}) {
        for (double m = -10.0; m <= 10.0; m += 0.37) {
            const double ea = models::solveKeplerEquation(m, ecc);
            const double residual =
                std::remainder(ea - ecc * std::sin(ea) - m, 2 * std::numbers::pi);
            EXPECT_LT(std::abs(residual), 1e-12) << "e=" << ecc << " M=" << m;
        }
    }
}

// Curtis, Example 4.3 (state vector to elements), run backwards (his Example 4.7 method):
// h = 58 310 km^2/s, e = 0.1712, i = 153.2 deg, RAAN = 255.3 deg, argument of perigee
// 20.07 deg, true anomaly 28.45 deg give r = (-6045, -3490, 2500) km and v = (-3.457, 6.618,
// 2.533) km/s. The elements are rounded to four figures (i to 0.05 deg = 6 km), hence 10 km and 10
// m/s.
TEST(OrbitElements, StateVectorMatchesCurtisExample4_3) {
    const double muKm = 398600.0;  // Curtis' value, km^3/s^2
    const double h = 58310.0;
    const double e = 0.1712;
    const double a = h * h / muKm / (1.0 - e * e) * 1e3;  // m
    const models::KeplerianElements el{
        a, e, 153.2 * kDeg, 255.3 * kDeg, 20.07 * kDeg, meanAnomalyFromTrue(28.45 * kDeg, e)};
    const models::OrbitState s = models::elementsToState(el, muKm * 1e9);
    EXPECT_LT((s.position - Eigen::Vector3d(-6045e3, -3490e3, 2500e3)).norm(), 10e3);
    EXPECT_LT((s.velocity - Eigen::Vector3d(-3.457e3, 6.618e3, 2.533e3)).norm(), 10.0);
}

// Vallado, Fundamentals of Astrodynamics and Applications (4th ed.), Example 2-6 (COE2RV):
// p = 11 067.790 km, e = 0.83285, i = 87.87 deg, RAAN = 227.89 deg, argument of perigee
// 53.38 deg, true anomaly 92.335 deg give r = (6525.368, 6861.532, 6449.119) km and
// v = (4.902279, 5.533140, -1.975710) km/s. Angles given to 0.01 deg (~1 km at 10 800 km).
TEST(OrbitElements, StateVectorMatchesValladoExample2_6) {
    const double e = 0.83285;
    const double p = 11067.790e3;
    const models::KeplerianElements el{p / (1.0 - e * e), e,
                                       87.87 * kDeg,      227.89 * kDeg,
                                       53.38 * kDeg,      meanAnomalyFromTrue(92.335 * kDeg, e)};
    const models::OrbitState s = models::elementsToState(el, kEarthGravitationalParameter);
    EXPECT_LT((s.position - Eigen::Vector3d(6525.368e3, 6861.532e3, 6449.119e3)).norm(), 2e3);
    EXPECT_LT((s.velocity - Eigen::Vector3d(4902.279, 5533.140, -1975.710)).norm(), 2.0);
}

// Two-body motion is periodic with T = 2 pi sqrt(a^3/mu) and conserves the specific energy
// -mu/(2a) (Curtis, eqs. 2.83 and 2.80; Vallado, sec. 1.3). Required: back to the start after one
// period to 1 m; energy constant to 1e-10 relative throughout.
TEST(OrbitPropagation, ReturnsToItsStartAfterOnePeriodAndConservesEnergy) {
    const double period = 5900.0;  // s
    const double a =
        std::cbrt(kEarthGravitationalParameter * std::pow(period / (2 * std::numbers::pi), 2));
    OrbitRig rig({a, 0.05, 51.6 * kDeg, 40.0 * kDeg, 75.0 * kDeg, 1.2});
    const Eigen::Vector3d r0 = rig.position();
    const Eigen::Vector3d v0 = rig.velocity();
    const double energy0 = -kEarthGravitationalParameter / (2 * a);
    EXPECT_NEAR(rig.value("SCDynamics.SCDyn_Y_OrbitalEnergy"), energy0, 1e-10 * std::abs(energy0));
    for (double t = 100.0; t <= period; t += 100.0) {
        ASSERT_TRUE(rig.runTo(t));
        const double energy = rig.value("SCDynamics.SCDyn_Y_OrbitalEnergy");
        EXPECT_LT(std::abs(energy - energy0), 1e-10 * std::abs(energy0)) << "t=" << t;
        if (t == 2900.0) {
            EXPECT_GT((rig.position() - r0).norm(), 1e6) << "half way round";
        }
    }
    EXPECT_LT((rig.position() - r0).norm(), 1.0);
    EXPECT_LT((rig.velocity() - v0).norm(), 1e-3);
}

// The f-and-g propagation of the state agrees with the elements at the advanced mean anomaly
// M0 + n t (Curtis, eq. 3.8), two independent paths of the same Kepler problem.
TEST(OrbitPropagation, AgreesWithTheElementsAtTheAdvancedMeanAnomaly) {
    const models::KeplerianElements el{7'078'137.0, 0.2,         98.19 * kDeg,
                                       10.0 * kDeg, 30.0 * kDeg, 0.3};
    OrbitRig rig(el);
    const double t = 1234.5;
    ASSERT_TRUE(rig.runTo(t));
    models::KeplerianElements later = el;
    later.meanAnomaly +=
        std::sqrt(kEarthGravitationalParameter / std::pow(el.semiMajorAxis, 3)) * t;
    const models::OrbitState expected =
        models::elementsToState(later, kEarthGravitationalParameter);
    EXPECT_LT((rig.position() - expected.position).norm(), 1e-3);
    EXPECT_LT((rig.velocity() - expected.velocity).norm(), 1e-6);
}

// A circular equatorial orbit (singular for the element form) propagates as a uniform circle:
// after a quarter period the position has turned 90 degrees about Z.
TEST(OrbitPropagation, HandlesACircularEquatorialOrbit) {
    const double a = 7e6;
    OrbitRig rig({a, 0.0, 0.0, 0.0, 0.0, 0.0});
    const double period =
        2 * std::numbers::pi * std::sqrt(a * a * a / kEarthGravitationalParameter);
    const Nanoseconds quarter = secondsToNanoseconds(period / 4);
    Task& once =
        rig.sim.scheduler().addTask("Quarter", {rig.sim.findEntryPoint("SCDynamics.Step")});
    rig.sim.scheduler().schedule(once, quarter, 0, 0);
    ASSERT_TRUE(rig.sim.run(quarter));
    EXPECT_LT((rig.position() - Eigen::Vector3d(0.0, a, 0.0)).norm(), 1e-3);
}

// The thesis steers the elements and then triggers the state-vector update (Table 6.7);
// a set on the position changes the orbit directly.
TEST(OrbitSteering, ElementsApplyOnUpdateStateVectorAndPositionSetsAreDirect) {
    OrbitRig rig({7e6, 0.0, 0.0, 0.0, 0.0, 0.0});
    ASSERT_TRUE(rig.runTo(10.0));
    rig.set("SCDynamics.SCDyn_P_SemiMajorAxis", "8000000");
    rig.set("SCDynamics.SCDyn_P_Eccentricity", "0.1");
    EXPECT_NEAR(rig.position().norm(), 7e6, 1e-3) << "the elements alone do not move the state";
    ASSERT_TRUE(rig.sim.execute({SteeringAction::Trigger, "SCDynamics.UpdateStateVector", {}}));
    EXPECT_NEAR(rig.position().norm(), 8e6 * (1.0 - 0.1), 1e-3) << "perigee at M = 0";

    // Position doubled at perigee speed: a new, larger orbit, still followed exactly.
    rig.set("SCDynamics.SCDyn_Y_Position_J", "[9000000,0,0]");
    ASSERT_TRUE(rig.runTo(10.1));
    EXPECT_NEAR(rig.position().norm(), 9e6, 50.0);
}

}  // namespace leme
