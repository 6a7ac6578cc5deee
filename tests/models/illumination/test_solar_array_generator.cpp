// SAG against the kinematics of a rate-limited drive (constant slew at the maximum rate until the
// commanded angle, thesis 6.1.3) and the cosine law of a flat array (Wertz & Larson, Space Mission
// Analysis and Design, 3rd ed., sec. 11.4: P = eta E A cos(theta)).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/illumination/solar_array_generator.h"
#include "tests/models/illumination/illumination_test_support.h"

namespace leme {

namespace {
using models::SolarArrayGenerator;

struct WingBench : testing::IlluminationBench {
    explicit WingBench(Nanoseconds period = 100'000'000) {
        add<SolarArrayGenerator>("SAG1");
        EXPECT_TRUE(set("SAG1.SAG_P_MaxRate", "0.1"));
        start({"SAG1.Step"}, period);
    }
};
}  // namespace

// 0 -> 1 rad at 0.1 rad/s: 0.5 rad after 5 s, exactly 1 rad from 10 s on.
TEST(SolarArrayGenerator, ReachesTheCommandedAngleAtItsMaximumRate) {
    WingBench bench;
    ASSERT_TRUE(bench.set("SAG1.SAG_U_CommandedAngle", "1"));
    bench.runFor(5'000'000'000);
    EXPECT_NEAR(bench.value("SAG1.SAG_Y_Angle"), 0.5, 1e-12);
    bench.runFor(5'000'000'000);
    EXPECT_NEAR(bench.value("SAG1.SAG_Y_Angle"), 1.0, 1e-12);
    bench.runFor(10'000'000'000);
    EXPECT_NEAR(bench.value("SAG1.SAG_Y_Angle"), 1.0, 1e-12);
}

// The drive takes the shorter way: to 2 pi - 0.3 it turns backwards through 0.
TEST(SolarArrayGenerator, TurnsTheShortWayRound) {
    WingBench bench;
    ASSERT_TRUE(bench.set("SAG1.SAG_U_CommandedAngle", std::to_string(2 * std::numbers::pi - 0.3)));
    bench.runFor(1'000'000'000);
    EXPECT_NEAR(bench.value("SAG1.SAG_Y_Angle"), 2 * std::numbers::pi - 0.1, 1e-9);
}

// The events at t bring the wing to t: at 1 Hz or 10 Hz it is at the same angle at 3 s.
TEST(SolarArrayGenerator, AngleDoesNotDependOnTheRate) {
    WingBench slow(1'000'000'000);
    WingBench fast(100'000'000);
    for (auto* bench : {&slow, &fast}) {
        ASSERT_TRUE(bench->set("SAG1.SAG_U_CommandedAngle", "2"));
        bench->runFor(3'000'000'000);
    }
    EXPECT_NEAR(slow.value("SAG1.SAG_Y_Angle"), 0.3, 1e-12);
    EXPECT_NEAR(fast.value("SAG1.SAG_Y_Angle"), 0.3, 1e-12);
}

// I = eta * packing * W * H * E * cos(theta) / V; normal +X at 0 deg.
TEST(SolarArrayGenerator, CurrentFollowsTheIncidence) {
    WingBench bench;
    const double full = 0.28 * 0.85 * 1.0 * 1.5 * 1361.0 / 28.0;
    ASSERT_TRUE(bench.set("SAG1.SAG_U_SunVector_B", "[2,0,0]"));
    bench.runFor(100'000'000);
    EXPECT_NEAR(bench.value("SAG1.SAG_Y_Current"), full, 1e-12);
    ASSERT_TRUE(bench.set("SAG1.SAG_U_SunVector_B", "[0.5,0,0.8660254037844386]"));
    bench.runFor(100'000'000);
    EXPECT_NEAR(bench.value("SAG1.SAG_Y_Current"), 0.5 * full, 1e-9);
    ASSERT_TRUE(bench.set("SAG1.SAG_U_SunVector_B", "[-1,0,0]"));
    bench.runFor(100'000'000);
    EXPECT_EQ(bench.value("SAG1.SAG_Y_Current"), 0.0);
    // Turned to 90 deg the normal is -Z (Ry(90) X), facing a Sun at -Z.
    ASSERT_TRUE(bench.set("SAG1.SAG_Y_Angle", std::to_string(std::numbers::pi / 2)));
    ASSERT_TRUE(bench.set("SAG1.SAG_U_CommandedAngle", std::to_string(std::numbers::pi / 2)));
    ASSERT_TRUE(bench.set("SAG1.SAG_U_SunVector_B", "[0,0,-1]"));
    bench.runFor(100'000'000);
    EXPECT_NEAR(bench.value("SAG1.SAG_Y_Current"), full, 1e-9);
    EXPECT_NEAR(bench.value("SAG1.SAG_Y_Normal_B", 2), -1.0, 1e-12);
}

// The geometry outputs follow the live parameters, for the CSS assembly's links.
TEST(SolarArrayGenerator, GeometryOutputsFollowTheParameters) {
    WingBench bench;
    ASSERT_TRUE(bench.set("SAG1.SAG_P_Width", "2.5"));
    ASSERT_TRUE(bench.set("SAG1.SAG_P_Side", "-1"));
    bench.runFor(100'000'000);
    EXPECT_EQ(bench.value("SAG1.SAG_Y_Width"), 2.5);
    EXPECT_EQ(bench.value("SAG1.SAG_Y_Side"), -1.0);
}

// store()/restore() carry the last-run time: a restored wing integrates from there.
TEST(SolarArrayGenerator, StoresItsLastRunTime) {
    WingBench bench;
    bench.runFor(2'000'000'000);
    auto& wing = static_cast<SolarArrayGenerator&>(*bench.sim->findModel("SAG1"));
    StateWriter writer;
    wing.store(writer);
    StateReader reader(writer.bytes().data(), writer.bytes().size());
    wing.restore(reader);
    EXPECT_TRUE(reader.atEnd());
}

}  // namespace leme
