// SunIrradiance: solar constant 1361 W/m2 at 1 AU (Kopp & Lean 2011, GRL 38, L01706) scaled by
// the inverse square of the distance, reduced by the shadow.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "models/environment/astro_constants.h"
#include "models/environment/eclipse.h"
#include "models/environment/sun.h"
#include "models/environment/sun_irradiance.h"
#include "tests/models/environment/environment_bench.h"

namespace leme::models {

namespace {
struct IrradianceBench {
    testing::EnvironmentBench bench;
    testing::Source& source = bench.add<testing::Source>("Source");
    IrradianceBench() {
        bench.add<SunIrradiance>("SunIrradiance");
        bench.start({{"Source.Y_SunPosition_J", "SunIrradiance.SunIrr_U_SunPosition_J"},
                     {"Source.Y_Position_J", "SunIrradiance.SunIrr_U_Position_J"}});
    }
    double irradiance() { return bench.value("SunIrradiance.SunIrr_Y_Irradiance"); }
};
}  // namespace

// By definition of the solar constant: 1361 W/m2 at exactly 1 AU, inverse square elsewhere.
TEST(SunIrradiance, IsTheSolarConstantAtOneAuAndFallsAsTheInverseSquare) {
    IrradianceBench b;
    b.source.sunPosition = {kAstronomicalUnit, 0, 0};
    b.source.position = {0, 0, 0};
    ASSERT_TRUE(b.bench.run(0.0));
    EXPECT_NEAR(b.irradiance(), 1361.0, 1e-9);
    b.source.position = {-kAstronomicalUnit, 0, 0};  // 2 AU from the Sun
    ASSERT_TRUE(b.bench.run(0.1));
    EXPECT_NEAR(b.irradiance(), 1361.0 / 4.0, 1e-9);
}

// Zero in the umbra, (1 - fraction) in the penumbra.
TEST(SunIrradiance, IsZeroInEclipseAndReducedInThePenumbra) {
    IrradianceBench b;
    b.source.sunPosition = {kAstronomicalUnit, 0, 0};
    b.source.position = {0, 0, 0};
    ASSERT_TRUE(
        b.bench.execute(SteeringAction::Set, "SunIrradiance.SunIrr_U_ShadowFraction", "0.25"));
    ASSERT_TRUE(b.bench.run(0.0));
    EXPECT_NEAR(b.irradiance(), 1361.0 * 0.75, 1e-9);
    ASSERT_TRUE(b.bench.execute(SteeringAction::Set, "SunIrradiance.SunIrr_U_Eclipse", "true"));
    ASSERT_TRUE(b.bench.run(0.1));
    EXPECT_EQ(b.irradiance(), 0.0);
}

// The whole chain Sun -> Eclipse -> SunIrradiance over 2014 at one step a day, never shadowed.
// Perihelion 2014 January 4 (0.98333 AU) and aphelion July 4 (1.01668 AU) (US Naval Observatory,
// "Earth's Seasons and Apsides"): 1361/0.98333^2 = 1407.5 W/m2 and 1361/1.01668^2 = 1316.7 W/m2,
// +3.4 % / -3.3 %. (The often-quoted 1321-1412 W/m2 are the same ratios on the older solar constant
// of 1366 W/m2.)
TEST(SunIrradiance, VariesThroughTheYearWithTheEarthSunDistance) {
    testing::EnvironmentBench bench;
    bench.add<Sun>("Sun");
    // Irradiance at the Earth's centre; the eclipse model looks from 50 000 km above the north
    // pole, where the shadow (within 24 degrees of the ecliptic) never falls.
    auto& source = bench.add<testing::Source>("Source");
    source.position = {0, 0, 0};
    source.vector = {0, 0, 5e7};
    bench.add<Eclipse>("Eclipse");
    bench.add<SunIrradiance>("SunIrradiance");
    bench.start({{"Sun.Sun_Y_Position_J", "Eclipse.Eclipse_U_SunPosition_J"},
                 {"Source.Y_Vector", "Eclipse.Eclipse_U_Position_J"},
                 {"Sun.Sun_Y_Position_J", "SunIrradiance.SunIrr_U_SunPosition_J"},
                 {"Source.Y_Position_J", "SunIrradiance.SunIrr_U_Position_J"},
                 {"Eclipse.Eclipse_Y_Status", "SunIrradiance.SunIrr_U_Eclipse"},
                 {"Eclipse.Eclipse_Y_ShadowFraction", "SunIrradiance.SunIrr_U_ShadowFraction"}},
                86'400'000'000, "2014-01-01T00:00:00Z");
    double highest = 0.0, lowest = 1e9, dayOfHighest = 0.0, dayOfLowest = 0.0;
    bench.sim.addInstantObserver([&](Nanoseconds now) {
        const double e = bench.value("SunIrradiance.SunIrr_Y_Irradiance");
        const double day = nanosecondsToSeconds(now) / 86400.0;
        if (e > highest) highest = e, dayOfHighest = day;
        if (e < lowest) lowest = e, dayOfLowest = day;
    });
    ASSERT_TRUE(bench.run(364 * 86400.0));
    EXPECT_NEAR(highest, 1361.0 / (0.98333 * 0.98333), 0.5);
    EXPECT_NEAR(lowest, 1361.0 / (1.01668 * 1.01668), 0.5);
    EXPECT_NEAR(dayOfHighest, 3.5, 2.0);   // 2014-01-04
    EXPECT_NEAR(dayOfLowest, 184.0, 2.0);  // 2014-07-04
}

}  // namespace leme::models
