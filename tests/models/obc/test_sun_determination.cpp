// The flight core's Sun determination and solar-array pointing against synthetic sensor currents
// from the cosine law (thesis 6.1.4, after Lopes et al. 2011).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "models/obc/flight/bapta_control.h"
#include "models/obc/flight/sun_determination.h"

namespace {

sun_det_params diagonalSensors() {
    sun_det_params p{};
    const double k = 1.0 / std::sqrt(3.0);
    for (int i = 0; i < SUN_DET_SENSOR_COUNT; ++i) {
        p.boresight_b[i] = {(i & 4) ? -k : k, (i & 2) ? -k : k, (i & 1) ? -k : k};
    }
    p.max_current = 1.0;
    p.current_threshold = 1e-3;
    p.min_elevation = 0.0;
    return p;
}

// I = I_max max(0, n . s): an ideal sensor with the Sun at s.
sun_det_inputs currentsFor(const sun_det_params& p, const Eigen::Vector3d& sun) {
    sun_det_inputs in{};
    const Eigen::Vector3d s = sun.normalized();
    for (int i = 0; i < SUN_DET_SENSOR_COUNT; ++i) {
        const Eigen::Vector3d n(p.boresight_b[i].x, p.boresight_b[i].y, p.boresight_b[i].z);
        in.current[i] = p.max_current * std::max(0.0, n.dot(s));
    }
    return in;
}

double angleTo(const sun_det_outputs& out, const Eigen::Vector3d& sun) {
    const Eigen::Vector3d s(out.sun_b.x, out.sun_b.y, out.sun_b.z);
    return std::atan2(s.cross(sun.normalized()).norm(), s.dot(sun.normalized()));
}

}  // namespace

// With three or more lit sensors and exact currents the least squares gives the Sun exactly.
TEST(SunDetermination, LeastSquaresRecoversTheSunFromThreeOrMoreSensors) {
    const sun_det_params p = diagonalSensors();
    for (const Eigen::Vector3d& sun : {Eigen::Vector3d(1, 0.2, 0.1), Eigen::Vector3d(-0.3, 1, 0.5),
                                       Eigen::Vector3d(0.2, -0.4, -1), Eigen::Vector3d(1, 1, 1)}) {
        const sun_det_inputs in = currentsFor(p, sun);
        sun_det_state state;
        sun_det_init(&state);
        sun_det_outputs out{};
        sun_det_step(&p, &in, &state, &out);
        EXPECT_TRUE(out.valid);
        EXPECT_GE(out.sensors_used, 3);
        EXPECT_LT(angleTo(out, sun), 1e-9) << sun.transpose();
        EXPECT_NEAR(std::hypot(out.sun_b.x, out.sun_b.y, out.sun_b.z), 1.0, 1e-12);
    }
}

// One lit sensor answers its boresight, two the minimum-norm solution in their plane; both are
// approximate (the degraded cases of thesis 6.6) but on the lit side.
TEST(SunDetermination, OneOrTwoSensorsStillAnswer) {
    sun_det_params p = diagonalSensors();
    const Eigen::Vector3d sun(1, 0.3, 0.2);
    sun_det_inputs in = currentsFor(p, sun);
    for (int i = 2; i < SUN_DET_SENSOR_COUNT; ++i) in.current[i] = 0.0;  // only CSS1, CSS2 lit
    sun_det_state state;
    sun_det_init(&state);
    sun_det_outputs out{};
    sun_det_step(&p, &in, &state, &out);
    EXPECT_TRUE(out.valid);
    EXPECT_EQ(out.sensors_used, 2);
    // the answer lies in the plane of the two normals, (1, 1, 0) and (0, 0, 1) spanned
    EXPECT_NEAR(out.sun_b.x, out.sun_b.y, 1e-12);
    EXPECT_LT(angleTo(out, sun), 0.5);

    in.current[1] = 0.0;
    sun_det_step(&p, &in, &state, &out);
    EXPECT_TRUE(out.valid);
    EXPECT_EQ(out.sensors_used, 1);
    const double k = 1.0 / std::sqrt(3.0);
    EXPECT_NEAR(out.sun_b.x, k, 1e-12);
    EXPECT_NEAR(out.sun_b.y, k, 1e-12);
    EXPECT_NEAR(out.sun_b.z, k, 1e-12);
}

TEST(SunDetermination, NoLitSensorIsInvalidAndKeepsTheLastVector) {
    const sun_det_params p = diagonalSensors();
    const Eigen::Vector3d sun(0.1, -1, 0.4);
    sun_det_inputs in = currentsFor(p, sun);
    sun_det_state state;
    sun_det_init(&state);
    sun_det_outputs out{};
    sun_det_step(&p, &in, &state, &out);
    ASSERT_TRUE(out.valid);
    const sun_det_outputs lit = out;
    for (double& c : in.current) c = 0.0;
    sun_det_step(&p, &in, &state, &out);
    EXPECT_FALSE(out.valid);
    EXPECT_EQ(out.sensors_used, 0);
    EXPECT_EQ(out.sun_b.x, lit.sun_b.x);
    EXPECT_EQ(out.sun_b.y, lit.sun_b.y);
    EXPECT_EQ(out.sun_b.z, lit.sun_b.z);
}

// The mask drops sensors that see the Sun lower than the minimum elevation over their plane:
// sin(elevation) = I / I_max.
TEST(SunDetermination, ElevationMaskLeavesOutGrazingSensors) {
    sun_det_params p = diagonalSensors();
    const Eigen::Vector3d sun(1, 0.05, 0.05);  // four +X sensors lit at about 33-38 deg
    const sun_det_inputs in = currentsFor(p, sun);
    sun_det_state state;
    sun_det_init(&state);
    sun_det_outputs out{};
    sun_det_step(&p, &in, &state, &out);
    EXPECT_EQ(out.sensors_used, 4);
    p.min_elevation = 0.6;  // 34.4 deg: leaves out the lowest
    sun_det_step(&p, &in, &state, &out);
    EXPECT_LT(out.sensors_used, 4);
    EXPECT_GT(out.sensors_used, 0);
    p.min_elevation = 1.2;  // 69 deg: none
    sun_det_step(&p, &in, &state, &out);
    EXPECT_FALSE(out.valid);
}

// The commanded wing normal (cos a, 0, -sin a) is the Sun's projection on the XZ plane, so the
// incidence cosine is the largest any angle gives.
TEST(BaptaControl, CommandMaximisesIncidence) {
    const bapta_params params{1e-3};
    bapta_state state;
    bapta_init(&state);
    for (const Eigen::Vector3d& sun :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-0.6, 0.5, 0.4), Eigen::Vector3d(0.1, -0.2, -1),
          Eigen::Vector3d(-1, 0.3, 0)}) {
        const Eigen::Vector3d s = sun.normalized();
        const bapta_inputs in{{s.x(), s.y(), s.z()}, 1};
        bapta_outputs out{};
        bapta_step(&params, &in, &state, &out);
        const double a = out.commanded_angle;
        EXPECT_GE(a, 0.0);
        EXPECT_LT(a, 2 * std::numbers::pi);
        const Eigen::Vector3d normal(std::cos(a), 0.0, -std::sin(a));
        EXPECT_NEAR(normal.dot(s), std::hypot(s.x(), s.z()), 1e-12) << sun.transpose();
    }
    // the Sun unknown: hold
    const double held = state.commanded_angle;
    const bapta_inputs dark{{0, 0, 1}, 0};
    bapta_outputs out{};
    bapta_step(&params, &dark, &state, &out);
    EXPECT_EQ(out.commanded_angle, held);
}
