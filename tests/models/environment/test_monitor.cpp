// Monitor: angles between vectors, checked on constructed geometry (exact trigonometry).

#include <gtest/gtest.h>

#include <cmath>

#include "models/environment/astro_constants.h"
#include "models/environment/monitor.h"
#include "tests/models/environment/environment_bench.h"

namespace leme::models {

TEST(Monitor, SunDeterminationAndPointingErrors) {
    testing::EnvironmentBench bench;
    bench.add<Monitor>("Monitor");
    bench.start({});
    // True Sun along body +X, determined Sun 1 degree off in the XY plane (not unit length).
    const double off = 1.0 * kRadiansPerDegree;
    ASSERT_TRUE(bench.execute(SteeringAction::Set, "Monitor.Mon_U_TrueSun_B", "[2, 0, 0]"));
    ASSERT_TRUE(bench.execute(
        SteeringAction::Set, "Monitor.Mon_U_DeterminedSun_B",
        "[" + std::to_string(std::cos(off)) + ", " + std::to_string(std::sin(off)) + ", 0]"));
    ASSERT_TRUE(bench.run(0.0));
    EXPECT_NEAR(bench.value("Monitor.Mon_Y_SunDetError"), off, 1e-6);
    EXPECT_NEAR(bench.value("Monitor.Mon_Y_SunPointingError"), 0.0, 1e-15);
    // True Sun behind the body (-X), determined along +Z.
    ASSERT_TRUE(bench.execute(SteeringAction::Set, "Monitor.Mon_U_TrueSun_B", "[-1, 0, 0]"));
    ASSERT_TRUE(bench.execute(SteeringAction::Set, "Monitor.Mon_U_DeterminedSun_B", "[0, 0, 1]"));
    ASSERT_TRUE(bench.run(0.1));
    EXPECT_NEAR(bench.value("Monitor.Mon_Y_SunDetError"), kPi / 2, 1e-15);
    EXPECT_NEAR(bench.value("Monitor.Mon_Y_SunPointingError"), kPi, 1e-15);
}

// Near zero, atan2(|a x b|, a . b) keeps resolution where acos(a . b) would round to 0.
TEST(Monitor, ResolvesMicroradianErrors) {
    testing::EnvironmentBench bench;
    bench.add<Monitor>("Monitor");
    bench.start({});
    ASSERT_TRUE(bench.execute(SteeringAction::Set, "Monitor.Mon_U_TrueSun_B", "[1, 0, 0]"));
    ASSERT_TRUE(
        bench.execute(SteeringAction::Set, "Monitor.Mon_U_DeterminedSun_B", "[1, 1e-8, 0]"));
    ASSERT_TRUE(bench.run(0.0));
    EXPECT_NEAR(bench.value("Monitor.Mon_Y_SunDetError"), 1e-8, 1e-20);
}

}  // namespace leme::models
