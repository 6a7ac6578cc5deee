// CSSAsbShadow and its eight CSS against hand-derived geometry. Reference: the cosine law of a
// photocell (Wertz, Spacecraft Attitude Determination and Control, 1978, sec. 6.1: I = I_max cos
// of the incidence) and the thesis's sensor arrangement (6.1.2, Figs 6.8-6.11). The expected
// values below follow from the geometry documented in css_assembly_shadow.h and
// solar_panel_geometry.h, worked by hand in each test's comment.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "models/illumination/css_assembly_shadow.h"
#include "tests/models/illumination/illumination_test_support.h"

namespace leme {

namespace {

using models::CssAssemblyShadow;

struct SensorBench : testing::IlluminationBench {
    SensorBench() {
        add<CssAssemblyShadow>("CSSAsbShadow");
        start({"CSSAsbShadow.Step"});
    }
    double current(int sensor) {
        return value("CSSAsbShadow/CSS" + std::to_string(sensor) + ".CSS_Y_Current");
    }
    bool shadow(int sensor) {
        return value("CSSAsbShadow/CSS" + std::to_string(sensor) + ".CSS_Y_Shadow") != 0.0;
    }
    void sun(const std::string& vector) {
        ASSERT_TRUE(set("CSSAsbShadow.CSS_U_SunVector_B", vector));
        runFor(100'000'000);
    }
};

std::string vectorText(double x, double y, double z) {
    return "[" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) + "]";
}

}  // namespace

// Identity attitude, Sun along CSS1's boresight (1,1,1)/sqrt3: cos = 1, so 1 mA. CSS2's
// boresight (1,1,-1)/sqrt3 is at cos = 1/3; CSS8's (-1,-1,-1)/sqrt3 faces away: 0.
TEST(CoarseSunSensor, SunAlongTheBoresightGivesFullScale) {
    SensorBench bench;
    bench.sun("[1,1,1]");
    EXPECT_NEAR(bench.current(1), 1.0, 1e-12);
    EXPECT_NEAR(bench.current(2), 1.0 / 3.0, 1e-12);
    EXPECT_EQ(bench.current(8), 0.0);
    EXPECT_NEAR(bench.value("CSSAsbShadow.CSS_Y_Currents", 0), 1.0, 1e-12);
    EXPECT_NE(bench.value("CSSAsbShadow.CSS_Y_Valid"), 0.0);
}

// 60 deg from CSS1's boresight b, towards p = (1,-1,0)/sqrt2 (perpendicular to b):
// s = cos60 b + sin60 p, cos(incidence) = 0.5, so 0.5 mA.
TEST(CoarseSunSensor, SixtyDegreesGivesHalfScale) {
    SensorBench bench;
    const double b = 1.0 / std::sqrt(3.0);
    const double p = 1.0 / std::sqrt(2.0);
    const double c = 0.5;
    const double s = std::sqrt(3.0) / 2.0;
    bench.sun(vectorText(c * b + s * p, c * b - s * p, c * b));
    EXPECT_NEAR(bench.current(1), 0.5, 1e-6);
    // Halving the irradiance halves the current (the 1361 W/m^2 reference).
    ASSERT_TRUE(bench.set("CSSAsbShadow.CSS_U_Irradiance", "680.5"));
    bench.runFor(100'000'000);
    EXPECT_NEAR(bench.current(1), 0.25, 1e-6);
}

// Sun behind the sensor plane (opposite the boresight, or just past 90 deg): no current.
TEST(CoarseSunSensor, SunBehindGivesZero) {
    SensorBench bench;
    bench.sun("[-1,-1,-1]");
    EXPECT_EQ(bench.current(1), 0.0);
    EXPECT_NEAR(bench.current(8), 1.0, 1e-12);
    // 91 deg from CSS1: s = cos91 b + sin91 p.
    const double b = 1.0 / std::sqrt(3.0);
    const double p = 1.0 / std::sqrt(2.0);
    const double c = std::cos(91.0 * std::numbers::pi / 180.0);
    const double s = std::sin(91.0 * std::numbers::pi / 180.0);
    bench.sun(vectorText(c * b + s * p, c * b - s * p, c * b));
    EXPECT_EQ(bench.current(1), 0.0);
}

// A field of view narrower than the incidence hides the Sun: 60 deg with a 50 deg half-angle.
TEST(CoarseSunSensor, OutsideTheFieldOfViewGivesZero) {
    SensorBench bench;
    ASSERT_TRUE(bench.set("CSSAsbShadow/CSS1.CSS_P_HalfAngle",
                          std::to_string(50.0 * std::numbers::pi / 180.0)));
    const double b = 1.0 / std::sqrt(3.0);
    const double p = 1.0 / std::sqrt(2.0);
    bench.sun(
        vectorText(0.5 * b + 0.8660254037844386 * p, 0.5 * b - 0.8660254037844386 * p, 0.5 * b));
    EXPECT_EQ(bench.current(1), 0.0);
}

// SAG1 (+Y wing) at 90 deg lies in the plane z = 0 (normal (0,0,-1)), spanning x in
// [-0.75, 0.75], y in [0.7, 1.7]. From CSS2 at (0.5, 0.5, -0.5) the ray towards the Sun
// (0.2, 1, 0.6) reaches z = 0 after t = 0.5/0.6, at (0.667, 1.333, 0): on the wing, so CSS2 is
// shadowed, though its incidence cos = 0.6/(sqrt3 |s|) = 0.293 would light it. At 0 deg the wing
// is the plane x = 0, behind the sensor as seen from the Sun: lit again.
TEST(CoarseSunSensor, ASolarPanelBetweenSunAndSensorCastsAShadow) {
    SensorBench bench;
    const double expectedLit = 0.6 / (std::sqrt(3.0) * std::sqrt(0.04 + 1.0 + 0.36));
    ASSERT_TRUE(bench.set("CSSAsbShadow.CSS_U_SAG1Angle", std::to_string(std::numbers::pi / 2)));
    bench.sun("[0.2,1,0.6]");
    EXPECT_TRUE(bench.shadow(2));
    EXPECT_EQ(bench.current(2), 0.0);

    ASSERT_TRUE(bench.set("CSSAsbShadow.CSS_U_SAG1Angle", "0"));
    bench.runFor(100'000'000);
    EXPECT_FALSE(bench.shadow(2));
    EXPECT_NEAR(bench.current(2), expectedLit, 1e-9);

    // The mirror image: SAG2 (-Y) at 90 deg shadows CSS4 (+X-Y-Z) from the Sun (0.2, -1, 0.6).
    ASSERT_TRUE(bench.set("CSSAsbShadow.CSS_U_SAG2Angle", std::to_string(std::numbers::pi / 2)));
    bench.sun("[0.2,-1,0.6]");
    EXPECT_TRUE(bench.shadow(4));
    EXPECT_EQ(bench.current(4), 0.0);

    // A narrower wing (width 0.5: y in [-1.2, -0.7]) no longer reaches the ray's hit at y = -1.33.
    ASSERT_TRUE(bench.set("CSSAsbShadow.CSS_U_SAG2Width", "0.5"));
    bench.runFor(100'000'000);
    EXPECT_FALSE(bench.shadow(4));
    EXPECT_NEAR(bench.current(4), expectedLit, 1e-9);
}

// CSS1's sensor frame: boresight b = (1,1,1)/sqrt3, azimuth 0 along (-1,-1,2)/sqrt6 (body +Z
// projected), azimuth 90 deg along b x that = (1,-1,0)/sqrt2. The Sun 60 deg off the boresight
// towards (1,-1,0) is at azimuth 90 deg, elevation 30 deg: inside a mask [80, 100] x [20, 40] deg,
// so shadowed. Towards (-1,1,0) (azimuth -90 deg) it is outside the mask: 0.5 mA.
TEST(CoarseSunSensor, AFixedMaskRegionCastsAShadow) {
    SensorBench bench;
    const double deg = std::numbers::pi / 180.0;
    ASSERT_TRUE(bench.set("CSSAsbShadow/CSS1.CSS_P_Mask1",
                          "[" + std::to_string(80 * deg) + "," + std::to_string(100 * deg) + "," +
                              std::to_string(20 * deg) + "," + std::to_string(40 * deg) + "]"));
    ASSERT_TRUE(bench.set("CSSAsbShadow/CSS1.CSS_P_Mask1Enabled", "true"));
    const double b = 1.0 / std::sqrt(3.0);
    const double p = 1.0 / std::sqrt(2.0);
    const double s = std::sqrt(3.0) / 2.0;
    bench.sun(vectorText(0.5 * b + s * p, 0.5 * b - s * p, 0.5 * b));
    EXPECT_TRUE(bench.shadow(1));
    EXPECT_EQ(bench.current(1), 0.0);

    bench.sun(vectorText(0.5 * b - s * p, 0.5 * b + s * p, 0.5 * b));
    EXPECT_FALSE(bench.shadow(1));
    EXPECT_NEAR(bench.current(1), 0.5, 1e-6);
}

// The albedo vector adds n . A / 1361 mA: with no direct Sun, 1361 W/m^2 from -Z gives CSS2
// (boresight z = -1/sqrt3) 1/sqrt3 mA and CSS1 (facing +Z) nothing.
TEST(CoarseSunSensor, AlbedoAddsItsCosineShare) {
    SensorBench bench;
    ASSERT_TRUE(bench.set("CSSAsbShadow.CSS_U_Irradiance", "0"));
    ASSERT_TRUE(bench.set("CSSAsbShadow.CSS_U_Albedo_B", "[0,0,-1361]"));
    bench.sun("[1,1,1]");
    EXPECT_NEAR(bench.current(2), 1.0 / std::sqrt(3.0), 1e-9);
    EXPECT_NEAR(bench.value("CSSAsbShadow/CSS2.CSS_Y_AlbedoCurrent"), 1.0 / std::sqrt(3.0), 1e-9);
    EXPECT_EQ(bench.current(1), 0.0);
    // Sun and albedo together saturate at 1 mA.
    ASSERT_TRUE(bench.set("CSSAsbShadow.CSS_U_Irradiance", "1361"));
    bench.sun("[1,1,-1]");
    EXPECT_EQ(bench.current(2), 1.0);
}

// A failed sensor reads 0 and clears the assembly's health flag; a forced child input holds
// against the assembly's own wiring (thesis Fig 5.9).
TEST(CoarseSunSensor, FailureClearsValidAndChildrenAreSteerable) {
    SensorBench bench;
    ASSERT_TRUE(bench.set("CSSAsbShadow/CSS3.CSS_P_Failed", "true"));
    bench.sun("[1,-1,1]");
    EXPECT_EQ(bench.current(3), 0.0);
    EXPECT_EQ(bench.value("CSSAsbShadow.CSS_Y_Valid"), 0.0);

    ASSERT_TRUE(bench.force("CSSAsbShadow/CSS1.CSS_U_PanelShadow", "true"));
    bench.sun("[1,1,1]");
    EXPECT_TRUE(bench.shadow(1));
    EXPECT_EQ(bench.current(1), 0.0);
}

}  // namespace leme
