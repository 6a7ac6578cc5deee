// ReactionWheels: torque and speed limits (thesis 6.9: 0.5 N m, 6000 rpm) and the momentum
// exchange with SCDynamics.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/dynamics/reaction_wheels.h"
#include "models/dynamics/sc_dynamics.h"
#include "tests/models/dynamics/dynamics_rig.h"

namespace leme {

namespace {
constexpr double kWheelInertia = 0.02;                                  // kg m^2, the default
constexpr double kSpeedLimit = 6000.0 * 2.0 * std::numbers::pi / 60.0;  // rad/s

struct WheelRig : testing::DynamicsRig {
    WheelRig() {
        add<models::ReactionWheels>("RW");
        start({"RW.Step"}, 100'000'000);
    }
    Eigen::Vector3d reaction() const { return vector("RW.RW_Y_ReactionTorque_B"); }
    Eigen::Vector3d speed() const { return vector("RW.RW_Y_Speed"); }
};
}  // namespace

// Thesis 6.9 (and issue 3): each wheel gives at most 0.5 N m. Below the limit the body gets the
// command; the wheel turns the other way at tau / J (Newton's second law for rotation).
TEST(ReactionWheels, TorqueSaturatesAtHalfANewtonMetre) {
    WheelRig rig;
    rig.set("RW.RW_U_TorqueCommand_B", "[2,-0.2,-3]");
    ASSERT_TRUE(rig.runTo(0.0));
    EXPECT_EQ(rig.reaction(), Eigen::Vector3d(0.5, -0.2, -0.5));
    ASSERT_TRUE(rig.runTo(1.0));
    EXPECT_NEAR(rig.reaction().x(), 0.5, 1e-12);
    EXPECT_NEAR(rig.reaction().y(), -0.2, 1e-12);
    EXPECT_NEAR(rig.reaction().z(), -0.5, 1e-12);
    EXPECT_NEAR(rig.speed().x(), -0.5 / kWheelInertia * 1.0, 1e-9);
    EXPECT_NEAR(rig.speed().y(), 0.2 / kWheelInertia * 1.0, 1e-9);
    EXPECT_NEAR(rig.speed().z(), 0.5 / kWheelInertia * 1.0, 1e-9);
}

// Thesis 6.9: 6000 rpm limit. At 0.5 N m a 0.02 kg m^2 wheel reaches 628.3 rad/s after 25.1 s;
// from then on it gives no torque in that direction, but can still be slowed down.
TEST(ReactionWheels, SpeedSaturatesAt6000RpmAndTheTorqueDrops) {
    WheelRig rig;
    rig.set("RW.RW_U_TorqueCommand_B", "[1,0,-1]");
    ASSERT_TRUE(rig.runTo(25.0));
    EXPECT_NEAR(rig.reaction().x(), 0.5, 1e-12) << "not yet at the limit";
    ASSERT_TRUE(rig.runTo(30.0));
    EXPECT_EQ(rig.speed().x(), -kSpeedLimit);
    EXPECT_EQ(rig.speed().z(), kSpeedLimit);
    EXPECT_EQ(rig.reaction(), Eigen::Vector3d::Zero());
    EXPECT_NEAR(rig.vector("RW.RW_Y_Momentum_B").z(), kWheelInertia * kSpeedLimit, 1e-12);
    rig.set("RW.RW_U_TorqueCommand_B", "[-0.3,0,0]");
    ASSERT_TRUE(rig.runTo(31.0));
    EXPECT_NEAR(rig.reaction().x(), -0.3, 1e-9) << "driving away from the limit works";
    EXPECT_NEAR(rig.speed().x(), -kSpeedLimit + 0.3 / kWheelInertia * 1.0, 1e-9);
}

// Linked into SCDynamics (reaction torque -> torque input, wheel momentum -> momentum input),
// body and wheels exchange momentum exactly: spun up about a principal axis from rest, the total
// I w + h stays zero (conservation of angular momentum; Wie, Space Vehicle Dynamics and Control,
// sec. 7.2 on momentum exchange devices), including past the wheel's saturation.
TEST(ReactionWheels, BodyAndWheelsExchangeMomentumExactly) {
    testing::DynamicsRig rig;
    rig.add<models::ReactionWheels>("RW");
    rig.add<models::SCDynamics>("SC");
    rig.set("SC.SCDyn_P_Inertia", "[20,0,0, 0,25,0, 0,0,15]");
    rig.set("RW.RW_U_TorqueCommand_B", "[0,0,0.4]");
    rig.link("RW.RW_Y_ReactionTorque_B", "SC.SCDyn_U_Torque_B");
    rig.link("RW.RW_Y_Momentum_B", "SC.SCDyn_U_WheelMomentum_B");
    rig.start({"RW.Step", "SC.Step"}, 100'000'000);
    ASSERT_TRUE(rig.runTo(60.0));
    const double bodyMomentum = 15.0 * rig.value("SC.SCDyn_Y_Rate_B", 2);
    const double wheelMomentum = rig.value("RW.RW_Y_Momentum_B", 2);
    EXPECT_NEAR(wheelMomentum, -kWheelInertia * kSpeedLimit, 1e-12) << "saturated by 60 s";
    EXPECT_NEAR(bodyMomentum + wheelMomentum, 0.0, 1e-12);
    EXPECT_NEAR(rig.vector("SC.SCDyn_Y_AngularMomentum_J").norm(), 0.0, 1e-12);
}

// Thesis 6.9, Table 6.7 node 0.2.1.1.2 ("Freeze RWx"): a frozen wheel keeps its speed whatever it
// is commanded, so it exchanges no momentum with the body; the other wheels are unaffected, and
// unfrozen it is driven again from the speed it kept.
TEST(ReactionWheels, AFrozenWheelKeepsItsSpeedAndGivesNoTorque) {
    WheelRig rig;
    rig.set("RW.RW_U_TorqueCommand_B", "[0.2,0.1,0]");
    ASSERT_TRUE(rig.runTo(1.0));
    const double frozenAt = rig.speed().x();
    EXPECT_NEAR(frozenAt, -0.2 / kWheelInertia * 1.0, 1e-9);
    rig.set("RW.RW_P_FrozenX", "true");
    ASSERT_TRUE(rig.runTo(3.0));
    EXPECT_EQ(rig.speed().x(), frozenAt);
    EXPECT_EQ(rig.reaction().x(), 0.0);
    EXPECT_NEAR(rig.reaction().y(), 0.1, 1e-12);
    EXPECT_NEAR(rig.speed().y(), -0.1 / kWheelInertia * 3.0, 1e-9);
    rig.set("RW.RW_P_FrozenX", "false");
    ASSERT_TRUE(rig.runTo(4.0));
    EXPECT_NEAR(rig.speed().x(), frozenAt - 0.2 / kWheelInertia * 1.0, 1e-9);
    EXPECT_NEAR(rig.reaction().x(), 0.2, 1e-9);
}

// A seized wheel stops within one step and its momentum passes to the body. Spun up from rest,
// body and wheel hold equal and opposite momenta (I w + h = 0); when the wheel seizes, h = 0, so
// conservation of angular momentum stops the body too.
TEST(ReactionWheels, ASeizedWheelStopsAndItsMomentumStopsTheBody) {
    testing::DynamicsRig rig;
    rig.add<models::ReactionWheels>("RW");
    rig.add<models::SCDynamics>("SC");
    rig.set("SC.SCDyn_P_Inertia", "[20,0,0, 0,25,0, 0,0,15]");
    rig.set("RW.RW_U_TorqueCommand_B", "[0,0,0.4]");
    rig.link("RW.RW_Y_ReactionTorque_B", "SC.SCDyn_U_Torque_B");
    rig.link("RW.RW_Y_Momentum_B", "SC.SCDyn_U_WheelMomentum_B");
    rig.start({"RW.Step", "SC.Step"}, 100'000'000);
    ASSERT_TRUE(rig.runTo(10.0));
    EXPECT_NEAR(rig.value("SC.SCDyn_Y_Rate_B", 2), 0.4 * 10.0 / 15.0, 1e-9) << "spun up";
    rig.set("RW.RW_P_FailedZ", "true");
    ASSERT_TRUE(rig.runTo(10.1));
    EXPECT_EQ(rig.value("RW.RW_Y_Speed", 2), 0.0);
    EXPECT_NEAR(rig.value("RW.RW_Y_ReactionTorque_B", 2), -0.4 * 10.0 / 0.1, 1e-6)
        << "the whole wheel momentum in one 0.1 s step";
    EXPECT_NEAR(rig.value("SC.SCDyn_Y_Rate_B", 2), 0.0, 1e-12);
    ASSERT_TRUE(rig.runTo(12.0));
    EXPECT_EQ(rig.value("RW.RW_Y_ReactionTorque_B", 2), 0.0) << "a seized wheel gives no torque";
    EXPECT_NEAR(rig.vector("SC.SCDyn_Y_AngularMomentum_J").norm(), 0.0, 1e-12);
}

}  // namespace leme
