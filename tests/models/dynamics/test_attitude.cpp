// SCDynamics' attitude: Euler's equations with the full inertia tensor and quaternion kinematics,
// integrated by RK4 and by CVODE, against conservation laws and closed-form solutions.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "models/dynamics/sc_dynamics.h"
#include "tests/models/dynamics/dynamics_rig.h"

namespace leme {

namespace {

struct SolverCase {
    const char* name;
    const char* solver;             // SCDyn_P_Solver
    const char* method;             // SCDyn_P_CvodeMethod
    const char* step;               // SCDyn_P_Step, s
    const char* relativeTolerance;  // SCDyn_P_RelativeTolerance (CVODE)
};

const SolverCase kSolvers[] = {
    {"RK4", "RK4", "Adams", "0.05", "1e-12"},
    {"CvodeAdams", "CVODE", "Adams", "1", "1e-12"},
    // BDF damps oscillatory modes and needs a tighter tolerance for the same accuracy.
    {"CvodeBdf", "CVODE", "BDF", "1", "1e-13"},
};

struct AttitudeRig : testing::DynamicsRig {
    AttitudeRig(const SolverCase& solver, const std::string& inertia, const std::string& rate,
                Nanoseconds period) {
        add<models::SCDynamics>("SC");
        set("SC.SCDyn_P_Solver", solver.solver);
        set("SC.SCDyn_P_CvodeMethod", solver.method);
        set("SC.SCDyn_P_Step", solver.step);
        set("SC.SCDyn_P_RelativeTolerance", solver.relativeTolerance);
        set("SC.SCDyn_P_Inertia", inertia);
        set("SC.SCDyn_Y_Rate_B", rate);
        start({"SC.Step"}, period);
    }
    Eigen::Vector3d momentum() const { return vector("SC.SCDyn_Y_AngularMomentum_J"); }
    double energy() const { return value("SC.SCDyn_Y_RotationalEnergy"); }
    Eigen::Vector3d rate() const { return vector("SC.SCDyn_Y_Rate_B"); }
};

class TorqueFree : public ::testing::TestWithParam<SolverCase> {};

}  // namespace

// A torque-free rigid body conserves its angular momentum in the inertial frame and its kinetic
// energy (Euler's equations; Curtis, Orbital Mechanics for Engineering Students, sec. "Torque-free
// motion"; Wertz, Spacecraft Attitude Determination and Control, sec. 16.1). Required: both
// constant to 1e-9 relative over one orbit (5900 s). A full tensor with products of inertia and
// a rate off every principal axis make the motion tumble.
TEST_P(TorqueFree, ConservesAngularMomentumAndEnergyOverAnOrbit) {
    AttitudeRig rig(GetParam(), "[12,0.5,-0.3, 0.5,15,0.2, -0.3,0.2,9]", "[0.02,-0.03,0.05]",
                    1'000'000'000);
    const Eigen::Vector3d h0 = rig.momentum();
    const double e0 = rig.energy();
    ASSERT_GT(h0.norm(), 0.0);
    double worstMomentum = 0.0;
    double worstEnergy = 0.0;
    for (double t = 100.0; t <= 5900.0; t += 100.0) {
        ASSERT_TRUE(rig.runTo(t));
        worstMomentum = std::max(worstMomentum, (rig.momentum() - h0).norm() / h0.norm());
        worstEnergy = std::max(worstEnergy, std::abs(rig.energy() - e0) / e0);
    }
    EXPECT_LT(worstMomentum, 1e-9);
    EXPECT_LT(worstEnergy, 1e-9);
    // The body did tumble: the rate moved well away from its start.
    EXPECT_GT((rig.rate() - Eigen::Vector3d(0.02, -0.03, 0.05)).norm(), 1e-3);
    RecordProperty("worstMomentum", std::to_string(worstMomentum));
    RecordProperty("worstEnergy", std::to_string(worstEnergy));
}

// An axisymmetric body (I1 = I2) spinning about its symmetry axis at w3 with a transverse rate
// nutates: w3 stays constant and the transverse rate turns in the body at
// lambda = (I3 - I1) / I1 * w3 (Curtis, "Torque-free motion", axisymmetric case; Kaplan, Modern
// Spacecraft Dynamics and Control, sec. 2.4):
//   w1 = w10 cos(lambda t) - w20 sin(lambda t),  w2 = w10 sin(lambda t) + w20 cos(lambda t).
TEST_P(TorqueFree, SymmetricBodyNutatesAsTheAnalyticSolution) {
    const double i1 = 10.0, i3 = 16.0, w10 = 0.03, w20 = -0.01, w3 = 0.2;
    AttitudeRig rig(GetParam(), "[10,0,0, 0,10,0, 0,0,16]", "[0.03,-0.01,0.2]", 100'000'000);
    const double lambda = (i3 - i1) / i1 * w3;
    for (double t : {1.0, 17.3, 100.0, 600.0}) {
        ASSERT_TRUE(rig.runTo(t));
        const Eigen::Vector3d w = rig.rate();
        const double c = std::cos(lambda * t), s = std::sin(lambda * t);
        EXPECT_NEAR(w.x(), w10 * c - w20 * s, 1e-10) << "t=" << t;
        EXPECT_NEAR(w.y(), w10 * s + w20 * c, 1e-10) << "t=" << t;
        EXPECT_NEAR(w.z(), w3, 1e-12) << "t=" << t;
    }
}

INSTANTIATE_TEST_SUITE_P(Solvers, TorqueFree, ::testing::ValuesIn(kSolvers),
                         [](const auto& solverCase) { return std::string(solverCase.param.name); });

// A constant torque T about a principal axis from rest: w = (T/I) t, and the body turns by
// (T/I) t^2 / 2 about that axis, q = (0, 0, sin(angle/2), cos(angle/2)) (Newton's second law
// for rotation; the rotation is about a fixed axis, so it integrates in closed form).
TEST(Attitude, ConstantTorqueAboutAPrincipalAxisSpinsUpAsTheClosedForm) {
    AttitudeRig rig(kSolvers[0], "[10,0,0, 0,20,0, 0,0,30]", "[0,0,0]", 100'000'000);
    rig.set("SC.SCDyn_U_Torque_B", "[0,0,0.2]");
    rig.set("SC.SCDyn_U_PerturbationTorque_B", "[0,0,0.1]");
    ASSERT_TRUE(rig.runTo(0.0));
    ASSERT_TRUE(rig.runTo(20.0));
    const double alpha = 0.3 / 30.0;  // rad/s^2
    // The first Step at t = 0 covers no interval, so the torque acts from 0 to 20 s.
    EXPECT_NEAR(rig.rate().z(), alpha * 20.0, 1e-12);
    const double angle = 0.5 * alpha * 20.0 * 20.0;
    const Eigen::Quaterniond q = rig.quaternion("SC.SCDyn_Y_Attitude_J");
    EXPECT_NEAR(q.z(), std::sin(angle / 2), 1e-10);
    EXPECT_NEAR(q.w(), std::cos(angle / 2), 1e-10);
    // Body X is along J2000 X turned by the angle about Z.
    const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(x.x(), std::cos(angle), 1e-9);
    EXPECT_NEAR(x.y(), std::sin(angle), 1e-9);
}

// The thesis "sets q" (Table 6.7): a set is read as given and normalised by the next Step.
TEST(Attitude, AnUnnormalisedQuaternionSetIsNormalisedByTheNextStep) {
    AttitudeRig rig(kSolvers[0], "[10,0,0, 0,10,0, 0,0,10]", "[0,0,0]", 100'000'000);
    ASSERT_TRUE(rig.runTo(1.0));
    rig.set("SC.SCDyn_Y_Attitude_J", "[0,0,1,1]");
    EXPECT_EQ(rig.value("SC.SCDyn_Y_Attitude_J", 2), 1.0) << "read as given";
    ASSERT_TRUE(rig.runTo(1.1));
    const Eigen::Quaterniond q = rig.quaternion("SC.SCDyn_Y_Attitude_J");
    EXPECT_NEAR(q.z(), std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-15);
}

// RK4 and CVODE are independent methods on the same equations: switching the solver parameter
// mid-run continues the motion, and both agree with each other (a regression cross-check).
TEST(Attitude, RK4AndCvodeAgreeAndTheSolverCanBeSwitchedWhileRunning) {
    const std::string inertia = "[12,0.5,-0.3, 0.5,15,0.2, -0.3,0.2,9]";
    AttitudeRig rk4(kSolvers[0], inertia, "[0.02,-0.03,0.05]", 100'000'000);
    AttitudeRig switched(kSolvers[0], inertia, "[0.02,-0.03,0.05]", 100'000'000);
    rk4.set("SC.SCDyn_U_Torque_B", "[0.001,0,-0.002]");
    switched.set("SC.SCDyn_U_Torque_B", "[0.001,0,-0.002]");
    ASSERT_TRUE(rk4.runTo(50.0));
    ASSERT_TRUE(switched.runTo(50.0));
    switched.set("SC.SCDyn_P_Solver", "CVODE");
    ASSERT_TRUE(rk4.runTo(300.0));
    ASSERT_TRUE(switched.runTo(300.0));
    EXPECT_LT((rk4.rate() - switched.rate()).norm(), 1e-9);
    EXPECT_LT(rk4.quaternion("SC.SCDyn_Y_Attitude_J")
                  .angularDistance(switched.quaternion("SC.SCDyn_Y_Attitude_J")),
              1e-8);
}

// An inertia that is not symmetric positive definite holds the run with a reason.
TEST(Attitude, ABadInertiaHoldsTheRunWithAReason) {
    AttitudeRig rig(kSolvers[0], "[10,0,0, 0,10,0, 0,0,10]", "[0,0,0]", 100'000'000);
    ASSERT_TRUE(rig.runTo(1.0));
    rig.set("SC.SCDyn_P_Inertia", "[10,0,0, 0,-10,0, 0,0,10]");
    const Result r = rig.sim.run(secondsToNanoseconds(2.0));
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("positive definite"), std::string::npos) << r.message;
}

}  // namespace leme
