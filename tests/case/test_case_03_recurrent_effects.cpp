// Case study 3 (thesis 6.5, Fig 6.23, Table 6.5): a recurrent effect in the Sun determination,
// replayed from scenarios/case-studies/03-recurrent-effects/recurrent-effects.journal: the Sun
// at azimuth 70 deg, elevation -2 deg, the attitude frozen along J2000, an albedo vector
// injected at azimuth -27 deg, elevation 38 deg. Table 6.5's four steps: (a) four sensors lit,
// no error; (b) the wings turned to the command shadow one sensor, three remain, no error;
// (c) the albedo tilts the determined Sun and the command; (d) the wings following it shadow a
// second sensor and the error grows again. The thesis's sensor numbers are Leme's through the
// README's mapping (thesis 2, 4, 6, 8 = Leme CSS6, CSS5, CSS2, CSS1).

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
const std::string kFolder = "scenarios/case-studies/03-recurrent-effects";

double current(const Simulator& sim, int k) {
    return value(sim, "CSSAsbShadow.CSS_Y_Currents", static_cast<std::size_t>(k - 1));
}

bool shadowed(const Simulator& sim, int k) {
    return value(sim, "CSSAsbShadow/CSS" + std::to_string(k) + ".CSS_Y_Shadow") != 0.0;
}

double errorDeg(const Simulator& sim) { return value(sim, "Monitor.Mon_Y_SunDetError") / kDegree; }

// The wing angle in (-180, 180] deg, so 359.9 deg reads -0.1.
double signedDeg(double radians) { return std::remainder(radians, 2 * kPi) / kDegree; }
double commandDeg(const Simulator& sim) {
    return signedDeg(value(sim, "BaptaController.Bapta_Y_CommandedAngle"));
}
double wingDeg(const Simulator& sim) { return signedDeg(value(sim, "SAG1.SAG_Y_Angle")); }

}  // namespace

TEST(CaseStudy03, AlbedoAndTheWingsShadowsAmplifyTheSunDeterminationError) {
    auto sim = loadScenarioFolder(kFolder);
    ASSERT_TRUE(sim);
    ASSERT_TRUE(case_test::scheduleJournalFile(*sim, kFolder + "/recurrent-effects.journal"));

    // (a) wings held at 50 deg (the thesis's 130): the four +Y sensors lit. Their currents are
    // Table 6.5's up to one factor, the irradiance (the thesis's 1353.6 W/m^2 against the
    // equinox's 1372 here): the thesis's 0.7155, 0.7556, 0.3229, 0.3630 for its CSS8, 6, 4, 2.
    ASSERT_TRUE(sim->run(seconds(4.9)));
    const std::array<int, 4> lit{1, 2, 5, 6};
    const std::array<double, 4> table{0.7155, 0.7556, 0.3229, 0.3630};
    const double scale = current(*sim, 1) / table[0];
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(current(*sim, lit[i]) / scale, table[i], 5e-4) << "CSS" << lit[i];
    }
    for (const int dark : {3, 4, 7, 8}) EXPECT_EQ(current(*sim, dark), 0.0) << dark;
    EXPECT_EQ(value(*sim, "SunDet.SunDet_Y_SensorsUsed"), 4.0);
    EXPECT_LT(errorDeg(*sim), 1e-6);
    // the command faces the Sun: thesis 174.17 deg in its convention, 180 - 174.17 in Leme's
    EXPECT_NEAR(commandDeg(*sim), 180 - 174.17, 0.01);

    // (b) the wings follow the command; the +Y wing now hides CSS6 (thesis CSS2). Three sensors
    // still determine the Sun exactly, and the command stays.
    ASSERT_TRUE(sim->run(seconds(9.9)));
    EXPECT_NEAR(wingDeg(*sim), 180 - 174.17, 0.01);
    EXPECT_TRUE(shadowed(*sim, 6));
    EXPECT_EQ(current(*sim, 6), 0.0);
    EXPECT_FALSE(shadowed(*sim, 5));
    EXPECT_EQ(value(*sim, "SunDet.SunDet_Y_SensorsUsed"), 3.0);
    EXPECT_LT(errorDeg(*sim), 1e-6);
    EXPECT_NEAR(commandDeg(*sim), 180 - 174.17, 0.01);
    const double currentBefore1 = current(*sim, 1);

    // (c) 100 W/m^2 of albedo: the -Y sensors the Sun leaves dark read the cosine of the albedo,
    // as in Table 6.5 (thesis CSS7 0.0712 = Leme CSS3; thesis CSS5 "0.1889", which n.A gives as
    // 0.0189: a misprint, = Leme CSS4; thesis CSS8 rises 0.0408 = Leme CSS1). The determined Sun
    // is some degrees off (thesis 4.24 deg) and the command moves towards 0 deg.
    ASSERT_TRUE(sim->run(seconds(10.05)));
    const Eigen::Vector3d albedo(70.212272, -35.77494, 61.566148);
    const auto albedoCurrent = [&](double sx, double sy, double sz) {
        return Eigen::Vector3d(sx, sy, sz).normalized().dot(albedo) / 1361.0;
    };
    EXPECT_NEAR(current(*sim, 3), albedoCurrent(1, -1, 1), 1e-9);
    EXPECT_NEAR(current(*sim, 3), 0.0712, 2e-4);
    EXPECT_NEAR(current(*sim, 4), 0.0189, 2e-4);
    EXPECT_NEAR(current(*sim, 1) - currentBefore1, 0.0408, 2e-4);
    const double errorC = errorDeg(*sim);
    EXPECT_GT(errorC, 1.0);
    EXPECT_LT(errorC, 10.0);
    EXPECT_LT(commandDeg(*sim), 180 - 174.17 - 3) << "the command follows the albedo";
    EXPECT_EQ(value(*sim, "SunDet.SunDet_Y_SensorsUsed"), 3.0)
        << "the albedo-only readings stay under the 10 deg mask";

    // (d) the wings at the new command shadow CSS5 (thesis CSS4) as well: two sensors left, and
    // the error much larger (thesis 30.07 deg). The command then barely moves (thesis 181.55 to
    // 180.76): the loop has settled on the wrong Sun.
    ASSERT_TRUE(sim->run(seconds(12)));
    EXPECT_NEAR(wingDeg(*sim), commandDeg(*sim), 0.01);
    EXPECT_TRUE(shadowed(*sim, 5));
    EXPECT_TRUE(shadowed(*sim, 6));
    EXPECT_EQ(value(*sim, "SunDet.SunDet_Y_SensorsUsed"), 2.0);
    const double errorD = errorDeg(*sim);
    EXPECT_GT(errorD, 3 * errorC);
    EXPECT_GT(errorD, 15.0);
    const double settled = commandDeg(*sim);
    ASSERT_TRUE(sim->run(seconds(20)));
    EXPECT_NEAR(commandDeg(*sim), settled, 0.01);
    EXPECT_NEAR(errorDeg(*sim), errorD, 0.01);
}

}  // namespace leme
