// Case study 1 (thesis 6.3, Figs 6.9-6.13): verifying the CSS shadow, BAPTA and irradiance
// models by steering the Sun and the wings, replayed from
// scenarios/case-studies/01-model-verification/model-verification.journal. Each scene holds
// 10 s and is checked half a second before the next. The references: the sensors' documented
// mounting (CSSk on the cube vertex of its signs, boresight along the body diagonal, cosine law
// scaled by irradiance / reference irradiance), the wing-facing law of the BAPTA (normal
// (cos a, 0, -sin a) along the Sun's projection on the body XZ plane) and the inverse square
// law of the irradiance. Which sensor is shadowed at each step is the thesis's finding carried to
// Leme's geometry (the README maps the numbering and gives the geometry behind each choice).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "tests/case/case_journal.h"
#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
const std::string kFolder = "scenarios/case-studies/01-model-verification";

// Vertex signs of CSS1..CSS8 (models/illumination/css_assembly_shadow.h).
constexpr std::array<std::array<double, 3>, 8> kSigns{{{1, 1, 1},
                                                       {1, 1, -1},
                                                       {1, -1, 1},
                                                       {1, -1, -1},
                                                       {-1, 1, 1},
                                                       {-1, 1, -1},
                                                       {-1, -1, 1},
                                                       {-1, -1, -1}}};

Eigen::Vector3d vector3(const Simulator& sim, const std::string& path) {
    return {value(sim, path, 0), value(sim, path, 1), value(sim, path, 2)};
}

Eigen::Vector3d sunInBody(const Simulator& sim) {
    return vector3(sim, "Sun_J2BF.FrameRot_Y_Vector_B").normalized();
}

std::string css(int k, const std::string& field) {
    return "CSSAsbShadow/CSS" + std::to_string(k) + "." + field;
}

double current(const Simulator& sim, int k) {
    return value(sim, "CSSAsbShadow.CSS_Y_Currents", static_cast<std::size_t>(k - 1));
}

// The cosine law for CSSk from its vertex: what a lit sensor must read.
double litCurrent(const Simulator& sim, int k) {
    const auto& s = kSigns[static_cast<std::size_t>(k - 1)];
    const Eigen::Vector3d boresight = Eigen::Vector3d(s[0], s[1], s[2]).normalized();
    const double cosine = std::max(0.0, boresight.dot(sunInBody(sim)));
    return value(sim, css(k, "CSS_P_MaxCurrent")) * cosine *
           value(sim, "SunIrradiance.SunIrr_Y_Irradiance") /
           value(sim, css(k, "CSS_P_ReferenceIrradiance"));
}

// In the field of view (the Sun above the sensor's plane) but behind a wing: no current.
void expectShadowed(const Simulator& sim, int k) {
    EXPECT_GT(litCurrent(sim, k), 0.0) << "CSS" << k << " should see the Sun but for the wing";
    EXPECT_NE(value(sim, css(k, "CSS_Y_Shadow")), 0.0) << "CSS" << k;
    EXPECT_EQ(current(sim, k), 0.0) << "CSS" << k;
}

void expectLit(const Simulator& sim, int k) {
    EXPECT_EQ(value(sim, css(k, "CSS_Y_Shadow")), 0.0) << "CSS" << k;
    EXPECT_GT(current(sim, k), 0.0) << "CSS" << k;
    EXPECT_NEAR(current(sim, k), litCurrent(sim, k), 1e-9) << "CSS" << k;
}

double angleDeg(const Simulator& sim, const std::string& path) {
    return value(sim, path) / kDegree;
}

// The wing angle that faces the Sun: normal (cos a, 0, -sin a) along the Sun's XZ projection.
double facingAngleDeg(const Eigen::Vector3d& sun) {
    const double a = std::atan2(-sun.z(), sun.x()) / kDegree;
    return a < 0 ? a + 360 : a;
}

std::unique_ptr<Simulator> replay() {
    auto sim = loadScenarioFolder(kFolder);
    EXPECT_TRUE(sim);
    if (!sim) return sim;
    EXPECT_TRUE(case_test::scheduleJournalFile(*sim, kFolder + "/model-verification.journal"));
    return sim;
}

}  // namespace

// Fig 6.9: with the wings at 180 deg and the Sun at -X+Y, the +Y wing hides the two +X+Y sensors
// (the thesis's "CSS1 and CSS2", Leme's CSS1 and CSS2); the knob at 60 deg lights them; the Sun
// raised 20 deg towards +Z puts CSS2 back in the shadow.
// Fig 6.10: the -Y wing at 45 deg hides CSS7 from a Sun at +X-Y and frees it at 315 deg. A sign
// inversion of SAG2's angle (Table 6.3's error 2) would swap the two, so the check catches it.
// Fig 6.11: the geometry dragged: offset 0.9 m, width 1.6 m, height 1.3 m hide CSS1 (thesis
// CSS8) and not CSS2 (thesis CSS6); a height of 2.2 m hides both.
TEST(CaseStudy01, ShadowsOfTheWingsFallOnTheSensorsTheThesisNames) {
    auto sim = replay();
    ASSERT_TRUE(sim);
    ASSERT_TRUE(sim->run(seconds(9.5)));
    EXPECT_NEAR(sunInBody(*sim).dot(Eigen::Vector3d(-0.422618, 0.906308, 0)), 1.0, 1e-6)
        << "the forced Sun position reaches the body frame";
    EXPECT_NEAR(angleDeg(*sim, "SAG1.SAG_Y_Angle"), 180, 1e-9);
    expectShadowed(*sim, 1);
    expectShadowed(*sim, 2);
    expectLit(*sim, 5);
    expectLit(*sim, 6);

    ASSERT_TRUE(sim->run(seconds(19.5)));
    EXPECT_NEAR(angleDeg(*sim, "SAG1.SAG_Y_Angle"), 60, 1e-9);
    expectLit(*sim, 1);
    expectLit(*sim, 2);

    ASSERT_TRUE(sim->run(seconds(29.5)));
    expectLit(*sim, 1);
    expectShadowed(*sim, 2);

    ASSERT_TRUE(sim->run(seconds(39.5)));
    EXPECT_NEAR(angleDeg(*sim, "SAG2.SAG_Y_Angle"), 45, 1e-9);
    expectShadowed(*sim, 7);
    ASSERT_TRUE(sim->run(seconds(49.5)));
    EXPECT_NEAR(angleDeg(*sim, "SAG2.SAG_Y_Angle"), 315, 1e-9);
    expectLit(*sim, 7);

    ASSERT_TRUE(sim->run(seconds(59.5)));
    expectLit(*sim, 1);
    expectLit(*sim, 2);
    ASSERT_TRUE(sim->run(seconds(69.5)));
    EXPECT_EQ(value(*sim, "CSSAsbShadow.CSS_U_SAG1Width"), 1.6) << "the drag reaches the shadows";
    expectShadowed(*sim, 1);
    expectLit(*sim, 2);
    ASSERT_TRUE(sim->run(seconds(79.5)));
    expectShadowed(*sim, 1);
    expectShadowed(*sim, 2);
}

// Fig 6.12: the BAPTA free again, the Sun along +X+Y+Z, -X+Y+Z, -X-Y-Z, +X-Y-Z: the Sun is
// determined from the CSS and both wings turn to +X+Z, -X+Z, -X-Z, +X-Z (315, 225, 135 and
// 45 deg), their normal 35.26 deg (asin(1/sqrt 3)) from the Sun.
TEST(CaseStudy01, BaptaTurnsTheWingsToTheDeterminedSun) {
    auto sim = replay();
    ASSERT_TRUE(sim);
    const double expected[] = {315, 225, 135, 45};
    for (int scene = 0; scene < 4; ++scene) {
        ASSERT_TRUE(sim->run(seconds(89.5 + 10 * scene)));
        EXPECT_LT(value(*sim, "Monitor.Mon_Y_SunDetError") / kDegree, 0.01) << scene;
        for (const char* wing : {"SAG1", "SAG2"}) {
            const std::string w = wing;
            EXPECT_NEAR(angleDeg(*sim, w + ".SAG_Y_Angle"), expected[scene], 0.01) << w;
            EXPECT_NEAR(angleDeg(*sim, w + ".SAG_Y_Incidence"),
                        std::asin(1 / std::sqrt(3.0)) / kDegree, 0.01)
                << w;
        }
    }
}

// Fig 6.13: the Sun at the year's irradiance extremes (1405 W/m^2 by December's solstice,
// 1310 W/m^2 by June's, from the distance: inverse square of 1361 W/m^2 at 1 AU), on both sides
// of each solstice. No sensor saturates or reads off the cosine law, the Sun is determined and
// the wings face it: "the model works well for nominal irradiance limits within a year".
TEST(CaseStudy01, IrradianceExtremesOfTheYearKeepTheModelsRight) {
    auto sim = replay();
    ASSERT_TRUE(sim);
    const double irradiance[] = {1405, 1405, 1310, 1310};
    for (int scene = 0; scene < 4; ++scene) {
        ASSERT_TRUE(sim->run(seconds(129.5 + 10 * scene)));
        // the forced distance is from the Earth's centre; the spacecraft is 7000 km off it
        EXPECT_NEAR(value(*sim, "SunIrradiance.SunIrr_Y_Irradiance"), irradiance[scene], 0.2);
        int lit = 0;
        for (int k = 1; k <= 8; ++k) {
            EXPECT_LT(current(*sim, k), value(*sim, css(k, "CSS_P_MaxCurrent"))) << k;
            if (current(*sim, k) > 0) {
                expectLit(*sim, k);
                ++lit;
            }
        }
        EXPECT_GE(lit, 3) << scene;
        EXPECT_LT(value(*sim, "Monitor.Mon_Y_SunDetError") / kDegree, 0.01) << scene;
        EXPECT_NEAR(angleDeg(*sim, "SAG1.SAG_Y_Angle"), facingAngleDeg(sunInBody(*sim)), 0.01);
    }
}

}  // namespace leme
