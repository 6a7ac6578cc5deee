// Eclipse (conical umbra after Longo & Rickman 1995, penumbra by disc overlap) against the
// closed-form shadow geometry of a circular orbit.
//
// Cone geometry: with the Sun at distance d, the umbral cone tangent to the Earth (radius Re)
// and the Sun (Rs) has half-angle asin((Rs - Re)/d) and its apex behind the Earth at
// Re d/(Rs - Re); a point at radius r is on its surface when its angle theta from the anti-Sun
// axis satisfies r sin(theta + asin((Rs - Re)/d)) = Re, so theta_u = asin(Re/r) - asin((Rs -
// Re)/d). The penumbral cone (apex between Earth and Sun) gives theta_p = asin(Re/r) + asin((Rs +
// Re)/d). The cylinder of the simplest model lies between them: theta_c = asin(Re/r). With the Sun
// at an angle beta from the orbit plane, a point at in-plane angle phi from the anti-Sun projection
// is at cos(theta) = cos(beta) cos(phi) from the anti-Sun axis.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "models/environment/astro_constants.h"
#include "models/environment/eclipse.h"
#include "models/environment/shadow_geometry.h"
#include "tests/models/environment/environment_bench.h"

namespace leme::models {

namespace {

constexpr double kRe = kEarthEquatorialRadius;
constexpr double kRs = kSunRadius;
constexpr double kD = kAstronomicalUnit;
constexpr double kMu = 3.986004418e14;   // m3/s2, Earth (IERS Conventions 2010)
constexpr double kRadius = kRe + 700e3;  // m, the baseline's 700 km orbit

double orbitRate(double radius) { return std::sqrt(kMu / (radius * radius * radius)); }

// A circular orbit in the plane of the unit vectors `first` (position at t = 0) and `second`.
class CircularOrbit : public Model {
  public:
    CircularOrbit(std::string name, double radius, Eigen::Vector3d first, Eigen::Vector3d second)
        : Model(std::move(name)), radius_(radius), first_(first), second_(second) {}
    void publish(Publisher& p) override {
        p.field("Y_Position_J", position_, {.unit = "m", .kind = FieldKind::Output});
        p.entryPoint(
            "Step", [this] { step(); }, "position at the current time");
    }
    void initialise() override { step(); }
    void step() {
        const double angle = orbitRate(radius_) * nanosecondsToSeconds(time().simulationTime());
        position_ = radius_ * (std::cos(angle) * first_ + std::sin(angle) * second_);
    }

  private:
    double radius_;
    Eigen::Vector3d first_, second_;
    Eigen::Vector3d position_{0, 0, 0};
};

struct Crossings {
    std::optional<double> umbraEntry, umbraExit, penumbraEntry, penumbraExit;
};

// One orbit at 10 Hz; the first instants at which the umbra flag and a non-zero shadow
// fraction start and stop, in seconds.
Crossings runOneOrbit(const Eigen::Vector3d& sunPosition, const Eigen::Vector3d& first,
                      const Eigen::Vector3d& second) {
    testing::EnvironmentBench bench;
    bench.add<CircularOrbit>("Orbit", kRadius, first, second);
    bench.add<testing::Source>("Source").sunPosition = sunPosition;
    bench.add<Eclipse>("Eclipse");
    bench.start({{"Orbit.Y_Position_J", "Eclipse.Eclipse_U_Position_J"},
                 {"Source.Y_SunPosition_J", "Eclipse.Eclipse_U_SunPosition_J"}});
    Crossings c;
    bool wasUmbra = false;
    bool wasShadowed = false;
    bench.sim.addInstantObserver([&](Nanoseconds now) {
        const double t = nanosecondsToSeconds(now);
        const bool umbra = bench.value("Eclipse.Eclipse_Y_Status") != 0.0;
        const bool shadowed = bench.value("Eclipse.Eclipse_Y_ShadowFraction") > 0.0;
        if (umbra && !wasUmbra && !c.umbraEntry) c.umbraEntry = t;
        if (!umbra && wasUmbra && !c.umbraExit) c.umbraExit = t;
        if (shadowed && !wasShadowed && !c.penumbraEntry) c.penumbraEntry = t;
        if (!shadowed && wasShadowed && !c.penumbraExit) c.penumbraExit = t;
        wasUmbra = umbra;
        wasShadowed = shadowed;
    });
    EXPECT_TRUE(bench.run(2 * kPi / orbitRate(kRadius)));
    return c;
}

// The 10 Hz sampling finds a crossing at most 0.1 s late; the requirement is 1 s.
constexpr double kTimeTolerance = 1.0;

}  // namespace

// Sun in the orbit plane (beta = 0), start at the sub-solar point: the shadow is entered at
// orbit angle pi - theta and left at pi + theta.
TEST(Eclipse, EntryAndExitMatchTheConeGeometryWithTheSunInTheOrbitPlane) {
    const Crossings c = runOneOrbit({kD, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
    const double n = orbitRate(kRadius);
    const double thetaU = std::asin(kRe / kRadius) - std::asin((kRs - kRe) / kD);
    const double thetaP = std::asin(kRe / kRadius) + std::asin((kRs + kRe) / kD);
    ASSERT_TRUE(c.umbraEntry && c.umbraExit && c.penumbraEntry && c.penumbraExit);
    EXPECT_NEAR(*c.umbraEntry, (kPi - thetaU) / n, kTimeTolerance);
    EXPECT_NEAR(*c.umbraExit, (kPi + thetaU) / n, kTimeTolerance);
    EXPECT_NEAR(*c.penumbraEntry, (kPi - thetaP) / n, kTimeTolerance);
    EXPECT_NEAR(*c.penumbraExit, (kPi + thetaP) / n, kTimeTolerance);
    // The penumbra lasts about 8 s at this altitude, the umbra about 35 minutes.
    EXPECT_GT(*c.umbraEntry - *c.penumbraEntry, 5.0);
    EXPECT_NEAR(*c.umbraExit - *c.umbraEntry, 2 * thetaU / n, kTimeTolerance);
}

// Sun 30 degrees out of the orbit plane (beta = 30 deg): the shadow arc shrinks to
// |phi| < acos(cos(theta) / cos(beta)) about the anti-Sun projection.
TEST(Eclipse, EntryAndExitMatchTheConeGeometryAtABetaAngleOf30Degrees) {
    const double beta = 30 * kRadiansPerDegree;
    const Eigen::Vector3d sun = kD * Eigen::Vector3d(std::cos(beta), 0, std::sin(beta));
    const Crossings c = runOneOrbit(sun, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
    const double n = orbitRate(kRadius);
    const double thetaU = std::asin(kRe / kRadius) - std::asin((kRs - kRe) / kD);
    const double thetaP = std::asin(kRe / kRadius) + std::asin((kRs + kRe) / kD);
    const double phiU = std::acos(std::cos(thetaU) / std::cos(beta));
    const double phiP = std::acos(std::cos(thetaP) / std::cos(beta));
    ASSERT_TRUE(c.umbraEntry && c.umbraExit && c.penumbraEntry && c.penumbraExit);
    EXPECT_NEAR(*c.umbraEntry, (kPi - phiU) / n, kTimeTolerance);
    EXPECT_NEAR(*c.umbraExit, (kPi + phiU) / n, kTimeTolerance);
    EXPECT_NEAR(*c.penumbraEntry, (kPi - phiP) / n, kTimeTolerance);
    EXPECT_NEAR(*c.penumbraExit, (kPi + phiP) / n, kTimeTolerance);
}

// Where the cylinder model would switch (theta_c = asin(Re/r)) the cone model is in the penumbra
// with about half the Sun's disc hidden (the cylinder's edge is near the penumbra's middle).
TEST(EarthShadow, CylinderEdgeIsInsideThePenumbra) {
    const double thetaC = std::asin(kRe / kRadius);
    const Eigen::Vector3d position =
        kRadius * Eigen::Vector3d(-std::cos(thetaC), std::sin(thetaC), 0);
    const EarthShadow shadow = earthShadow({kD, 0, 0}, position, kRe, kRs);
    EXPECT_FALSE(shadow.umbra);
    EXPECT_GT(shadow.fraction, 0.3);
    EXPECT_LT(shadow.fraction, 0.7);
}

// Limiting cases of the disc geometry.
TEST(EarthShadow, LitUmbraAndAnnularCases) {
    const Eigen::Vector3d sun{kD, 0, 0};
    // Between the Earth and the Sun, and beside the Earth: fully lit.
    EXPECT_EQ(earthShadow(sun, {kRadius, 0, 0}, kRe, kRs).fraction, 0.0);
    EXPECT_EQ(earthShadow(sun, {0, kRadius, 0}, kRe, kRs).fraction, 0.0);
    // Behind the Earth on the axis: umbra.
    const EarthShadow behind = earthShadow(sun, {-kRadius, 0, 0}, kRe, kRs);
    EXPECT_TRUE(behind.umbra);
    EXPECT_EQ(behind.fraction, 1.0);
    // Beyond the umbra's apex (Re d / (Rs - Re) = 1.38e9 m) on the axis: an annular eclipse,
    // hidden fraction = (apparent Earth radius / apparent Sun radius)^2.
    const Eigen::Vector3d far{-3e9, 0, 0};
    const EarthShadow annular = earthShadow(sun, far, kRe, kRs);
    const double earthDisc = std::asin(kRe / 3e9);
    const double sunDisc = std::asin(kRs / (kD + 3e9));
    EXPECT_FALSE(annular.umbra);
    EXPECT_NEAR(annular.fraction, earthDisc * earthDisc / (sunDisc * sunDisc), 1e-12);
}

// The fraction grows monotonically from 0 to 1 across the penumbra.
TEST(EarthShadow, FractionIsMonotonicAcrossThePenumbra) {
    const double thetaU = std::asin(kRe / kRadius) - std::asin((kRs - kRe) / kD);
    const double thetaP = std::asin(kRe / kRadius) + std::asin((kRs + kRe) / kD);
    double previous = 0.0;
    for (int i = 0; i <= 100; ++i) {
        const double theta = thetaP - (thetaP - thetaU) * i / 100.0;
        const Eigen::Vector3d position =
            kRadius * Eigen::Vector3d(-std::cos(theta), std::sin(theta), 0);
        const double fraction = earthShadow({kD, 0, 0}, position, kRe, kRs).fraction;
        EXPECT_GE(fraction, previous - 1e-12) << i;
        previous = fraction;
    }
    EXPECT_GT(previous, 0.999);
}

}  // namespace leme::models
