// TRIAD and gyro propagation of the flight core against known rotations, and its modes.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "models/obc/flight/attitude_determination.h"
#include "models/obc/flight/flight_math.h"

namespace {

flight_vec3 v3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
flight_quat q4(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
Eigen::Quaterniond eigen(const flight_quat& q) { return {q.w, q.x, q.y, q.z}; }

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return a.angularDistance(b);
}

}  // namespace

// Reference vectors rotated into the body by a known attitude give that attitude back.
TEST(Triad, RecoversAKnownRotation) {
    const Eigen::Quaterniond truth(
        Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
    const Eigen::Vector3d sunJ = Eigen::Vector3d(0.9, 0.4, 0.17).normalized();
    const Eigen::Vector3d magJ(2e-5, -1e-5, 3e-5);
    // v_B = q* v_J q
    const Eigen::Vector3d sunB = truth.conjugate() * sunJ;
    const Eigen::Vector3d magB = truth.conjugate() * magJ;
    flight_quat q{};
    ASSERT_TRUE(attdet_triad(v3(sunB), v3(magB), v3(sunJ), v3(magJ), 0.01, &q));
    EXPECT_LT(angleBetween(eigen(q), truth), 1e-12);
}

TEST(Triad, RefusesParallelVectors) {
    const Eigen::Vector3d s(1, 0, 0);
    flight_quat q{};
    EXPECT_FALSE(attdet_triad(v3(s), v3(2 * s), v3(s), v3(3 * s), 0.01, &q));
}

// A constant body rate over dt turns the attitude by exp(w dt / 2), exactly.
TEST(GyroPropagation, MatchesTheClosedFormRotation) {
    const Eigen::Quaterniond start(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
    const Eigen::Vector3d rate(0.01, -0.02, 0.03);
    flight_quat q = q4(start);
    for (int i = 0; i < 100; ++i) q = attdet_propagate(q, v3(rate), 0.1);
    const Eigen::Quaterniond expected =
        start * Eigen::Quaterniond(Eigen::AngleAxisd(rate.norm() * 10.0, rate.normalized()));
    EXPECT_LT(angleBetween(eigen(q), expected), 1e-12);
}

// STR refreshes q_init; GYRO propagates it; [0,0,0,0] stops the propagation.
TEST(AttitudeDetermination, QinitIsRefreshedAndCanBeInvalidated) {
    const attdet_params params{0.05};
    attdet_state state;
    attdet_init(&state);
    EXPECT_FALSE(flight_quat_is_valid(state.q_init));

    const Eigen::Quaterniond str(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
    attdet_inputs in{};
    in.mode_command = ATTDET_MODE_STR;
    in.str_attitude_j = q4(str);
    in.str_valid = 1;
    in.rate_b = {0, 0, 0.01};
    in.rate_valid = 1;
    in.dt = 0.1;
    attdet_outputs out{};
    attdet_step(&params, &in, &state, &out);
    EXPECT_TRUE(out.valid);
    EXPECT_EQ(out.mode, ATTDET_MODE_STR);
    EXPECT_LT(angleBetween(eigen(state.q_init), str), 1e-12);

    in.mode_command = ATTDET_MODE_GYRO;
    attdet_step(&params, &in, &state, &out);
    EXPECT_TRUE(out.valid);
    EXPECT_NEAR(angleBetween(eigen(out.attitude_j), str), 0.001, 1e-12);

    state.q_init = flight_quat{0, 0, 0, 0};
    attdet_step(&params, &in, &state, &out);
    EXPECT_FALSE(out.valid);

    in.mode_command = ATTDET_MODE_STR;
    attdet_step(&params, &in, &state, &out);
    EXPECT_TRUE(flight_quat_is_valid(state.q_init));
}
