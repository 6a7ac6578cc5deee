// The flight core's PD controller on a rigid body integrated here (Euler's equations with the
// baseline's inertia), and its modes, limit and nadir target.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "models/obc/flight/attitude_control.h"

namespace {

flight_vec3 v3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
flight_quat q4(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
Eigen::Vector3d eigen(const flight_vec3& v) { return {v.x, v.y, v.z}; }

// The baseline spacecraft (310, 360, 530 kg m^2) under the controller at 10 Hz, torque held
// over each 0.1 s and the body integrated in 1 ms steps.
struct Plant {
    Eigen::Matrix3d inertia = Eigen::Vector3d(310, 360, 530).asDiagonal();
    Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};
    Eigen::Vector3d rate{0, 0, 0};

    void advance(const Eigen::Vector3d& torque, double duration) {
        const double h = 1e-3;
        for (int i = 0; i < static_cast<int>(std::lround(duration / h)); ++i) {
            const Eigen::Vector3d accel = inertia.inverse() * (torque - rate.cross(inertia * rate));
            rate += accel * h;
            const double angle = rate.norm() * h;
            if (angle > 0)
                attitude =
                    attitude * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate.normalized()));
            attitude.normalize();
        }
    }
};

// Runs inertial-mode control to `target` for `seconds`; returns the final error angle.
double runInertial(Plant& plant, const Eigen::Quaterniond& target, double limit, double seconds) {
    attitude_control_params params{CTRL_MODE_INERTIAL, 100.0, 400.0, limit, q4(target)};
    for (int k = 0; k < static_cast<int>(seconds * 10); ++k) {
        attitude_control_inputs in{};
        in.attitude_j = q4(plant.attitude);
        in.attitude_valid = 1;
        in.rate_b = v3(plant.rate);
        in.rate_valid = 1;
        attitude_control_outputs out{};
        attitude_control_step(&params, &in, &out);
        if (limit > 0) {
            EXPECT_LE(eigen(out.torque_b).norm(), limit + 1e-9);
        }
        plant.advance(eigen(out.torque_b), 0.1);
    }
    return plant.attitude.angularDistance(target);
}

}  // namespace

TEST(AttitudeControl, PdConvergesToAnInertialTarget) {
    Plant plant;
    const Eigen::Quaterniond target(
        Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, -2, 0.5).normalized()));
    EXPECT_LT(runInertial(plant, target, 0.0, 60.0), 1e-3);
    EXPECT_LT(plant.rate.norm(), 1e-4);
}

TEST(AttitudeControl, TorqueLimitSlowsTheConvergence) {
    const Eigen::Quaterniond target(Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()));
    Plant unlimited;
    Plant limited;
    const double errorUnlimited = runInertial(unlimited, target, 0.0, 20.0);
    const double errorLimited = runInertial(limited, target, 5.0, 20.0);
    EXPECT_LT(errorUnlimited, 0.02);
    EXPECT_GT(errorLimited, 5 * errorUnlimited);
}

TEST(AttitudeControl, StandbyCommandsNoTorqueAndSunPointingTurnsXToTheSun) {
    attitude_control_params params{CTRL_MODE_STANDBY, 100.0, 400.0, 0.0, {0, 0, 0, 1}};
    attitude_control_inputs in{};
    in.sun_b = {0, 1, 0};
    in.sun_valid = 1;
    in.rate_b = {0.1, 0.2, 0.3};
    in.rate_valid = 1;
    attitude_control_outputs out{};
    attitude_control_step(&params, &in, &out);
    EXPECT_EQ(eigen(out.torque_b).norm(), 0.0);
    EXPECT_FALSE(out.active);

    params.mode = CTRL_MODE_SUN_POINTING;
    in.rate_b = {0, 0, 0};
    attitude_control_step(&params, &in, &out);
    EXPECT_TRUE(out.active);
    // the Sun on +Y: a positive turn about +Z brings +X onto it
    EXPECT_NEAR(out.pointing_error, std::numbers::pi / 2, 1e-12);
    EXPECT_GT(out.torque_b.z, 0.0);
    EXPECT_NEAR(out.torque_b.x, 0.0, 1e-12);
    EXPECT_NEAR(out.torque_b.y, 0.0, 1e-12);
}

// Nadir target: +Z towards the Earth's centre, +X along the velocity of a circular orbit.
TEST(AttitudeControl, NadirTargetPointsZDownAndXAlongTheVelocity) {
    const Eigen::Vector3d r(7e6, 1e6, -2e6);
    const Eigen::Vector3d v = Eigen::Vector3d(0.3, -1, 0.6).cross(r).normalized() * 7500.0;
    flight_quat q{};
    ASSERT_TRUE(attitude_control_nadir_target(v3(r), v3(v), &q));
    const Eigen::Quaterniond target(q.w, q.x, q.y, q.z);
    EXPECT_LT((target * Eigen::Vector3d::UnitZ() - (-r.normalized())).norm(), 1e-12);
    EXPECT_LT((target * Eigen::Vector3d::UnitX() - v.normalized()).norm(), 1e-12);
}
