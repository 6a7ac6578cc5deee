// Case study 9 (thesis 6.11, Figs 6.49-6.51): the albedo's spatial resolution and reflectivity
// table, steered while the spacecraft points to nadir over the lit west coast of South America
// (scenarios/case-studies/09-spatial-resolution). The thesis's numbers (errors of about 6, 12 and
// 18 deg; 10 to 10.6 deg) come from its grid, orbit and instant, which it does not give; the
// checks are the orderings those numbers show (README.md says why).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/persist.h"
#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

namespace {

const std::string kFolder = "scenarios/case-studies/09-spatial-resolution";
constexpr double kInstant = 100.0;   // s: nadir, over the coast near 25 deg S, 70 deg W
constexpr double kPassStart = 60.0;  // s: the pass over the coast, south to north
constexpr double kPassEnd = 160.0;
const std::string kLowResolution = "0.17453292519943295";    // rad: 10 deg, the scenario's
const std::string kHighResolution = "0.017453292519943295";  // rad: 1 deg

std::unique_ptr<Simulator> load() { return loadScenarioFolder(kFolder); }

void setResolution(Simulator& sim, const std::string& radians) {
    setField(sim, "Albedo.Albedo_P_LatResolution", radians);
    setField(sim, "Albedo.Albedo_P_LonResolution", radians);
}

double sunDetErrorDeg(const Simulator& sim) {
    return degrees(value(sim, "Monitor.Mon_Y_SunDetError"));
}

// Angle between body +Z and nadir, from the true attitude and position.
double nadirErrorDeg(const Simulator& sim) {
    const std::string q = "SCDynamics.SCDyn_Y_Attitude_J";
    const Eigen::Quaterniond attitude(value(sim, q, 3), value(sim, q, 0), value(sim, q, 1),
                                      value(sim, q, 2));
    const std::string r = "SCDynamics.SCDyn_Y_Position_J";
    const Eigen::Vector3d nadir =
        -Eigen::Vector3d(value(sim, r, 0), value(sim, r, 1), value(sim, r, 2)).normalized();
    const Eigen::Vector3d z = attitude.normalized() * Eigen::Vector3d::UnitZ();
    return degrees(std::acos(std::clamp(z.dot(nadir), -1.0, 1.0)));
}

// The largest change of the Sun determination error from one 0.1 s step to the next over the
// pass, at a resolution.
double largestErrorJump(const std::string& resolution) {
    auto sim = load();
    if (!sim) return NAN;
    setResolution(*sim, resolution);
    EXPECT_TRUE(sim->run(seconds(kPassStart)));
    double previous = sunDetErrorDeg(*sim);
    double largest = 0;
    const auto id = sim->addInstantObserver([&](Nanoseconds) {
        const double e = sunDetErrorDeg(*sim);
        largest = std::max(largest, std::abs(e - previous));
        previous = e;
    });
    EXPECT_TRUE(sim->run(seconds(kPassEnd)));
    sim->removeInstantObserver(id);
    std::printf("resolution %s rad: largest step-to-step jump %.4f deg\n", resolution.c_str(),
                largest);
    return largest;
}

}  // namespace

// Fig 6.49-6.50: pointing to nadir over lit ground, all eight sensors see albedo, even those on
// the -Z side (they see the Earth near the horizon: from 700 km it spans 64 deg from nadir, and a
// -Z sensor's field of view reaches 35 deg from nadir).
TEST(Case09SpatialResolution, EverySensorSeesAlbedoOverLitGround) {
    auto sim = load();
    ASSERT_TRUE(sim);
    setResolution(*sim, kHighResolution);
    ASSERT_TRUE(sim->run(seconds(kInstant)));
    EXPECT_LT(nadirErrorDeg(*sim), 0.5);
    EXPECT_FALSE(value(*sim, "Eclipse.Eclipse_Y_Status") != 0);
    for (int i = 1; i <= 8; ++i) {
        const std::string path = "CSSAsbShadow/CSS" + std::to_string(i) + ".CSS_Y_AlbedoCurrent";
        EXPECT_GT(value(*sim, path), 0.0) << path;
    }
}

// 6.11: at the same instant, the annual mean gives about 12 deg, mean + 1 sigma over 18 deg and
// mean - 1 sigma under 6 deg: more reflected light, a larger error. From one snapshot, so the
// three differ in the table alone.
TEST(Case09SpatialResolution, OneSigmaMoreReflectivityMeansMoreErrorAndLessMeansLess) {
    auto sim = load();
    ASSERT_TRUE(sim);
    setResolution(*sim, kHighResolution);
    ASSERT_TRUE(sim->run(seconds(kInstant)));
    StateWriter snapshot;
    sim->storeState(snapshot);
    double error[3] = {0, 0, 0};
    for (int k = -1; k <= 1; ++k) {
        ASSERT_TRUE(sim->restoreState(snapshot.bytes().data(), snapshot.bytes().size()));
        setField(*sim, "Albedo.Albedo_P_SigmaFactor", std::to_string(k));
        ASSERT_TRUE(sim->run(seconds(kInstant + 0.1)));
        error[k + 1] = sunDetErrorDeg(*sim);
    }
    std::printf("Sun determination error: -1 sigma %.3f, mean %.3f, +1 sigma %.3f deg\n", error[0],
                error[1], error[2]);
    EXPECT_LT(error[0], error[1]);
    EXPECT_LT(error[1], error[2]);
}

// Fig 6.51: over the steep gradient the coarse grid makes the error jump; the fine grid turns
// the same crossing into a smooth change.
TEST(Case09SpatialResolution, TheErrorJumpsLessAtHighResolution) {
    const double low = largestErrorJump(kLowResolution);
    const double high = largestErrorJump(kHighResolution);
    EXPECT_LT(high, low);
}

}  // namespace leme
