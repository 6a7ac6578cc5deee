// GeomagDP: the IGRF-12 dipole (Thebault et al. 2015) and the Earth rotation (GMST, IAU 1982)
// it uses between Earth-fixed axes and J2000.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "models/environment/astro_constants.h"
#include "models/environment/geomag_dipole.h"
#include "models/environment/sidereal_time.h"
#include "tests/models/environment/environment_bench.h"

namespace leme::models {

namespace {

constexpr double kA = 6371200.0;                                        // m, IGRF reference radius
constexpr double kRadius = kEarthEquatorialRadius + 700e3;              // m, 700 km altitude
const Eigen::Vector3d kDipole2015{-1501.0e-9, 4797.1e-9, -29442.0e-9};  // (g11, h11, g10), T

double hmsToRadians(double h, double m, double s) {
    return (h + m / 60 + s / 3600) * 15 * kRadiansPerDegree;
}

// The field at an Earth-fixed position, put in J2000 for the model by the GMST of the instant.
struct DipoleBench {
    testing::EnvironmentBench bench;
    testing::Source& source = bench.add<testing::Source>("Source");
    explicit DipoleBench(const std::string& epochUtc, Nanoseconds period = 100'000'000) {
        bench.add<GeomagDP>("GeomagDP");
        bench.start({{"Source.Y_Position_J", "GeomagDP.GeomagDP_U_Position_J"}}, period, epochUtc);
    }
    // Earth-fixed -> J2000 at simulation time t (s).
    Eigen::AngleAxisd earthToJ2000(double t) const {
        const TaiNanoseconds instant = bench.sim.timeKeeper().epoch() + secondsToNanoseconds(t);
        return Eigen::AngleAxisd(greenwichMeanSiderealTime(julianDateUtc(instant)),
                                 Eigen::Vector3d::UnitZ());
    }
    // Field in J2000 at the Earth-fixed position at the instant t.
    Eigen::Vector3d fieldAt(const Eigen::Vector3d& earthFixed, double t) {
        source.position = earthToJ2000(t) * earthFixed;
        EXPECT_TRUE(bench.run(t));
        return bench.vector("GeomagDP.GeomagDP_Y_Field_J");
    }
};

}  // namespace

// Meeus, Astronomical Algorithms, example 12.a: 1987 April 10, 0h UT, GMST = 13h10m46.3668s;
// example 12.b: 1987 April 10, 19h21m00s UT, GMST = 8h34m57.0896s. Both are given to 1e-4 s
// (7e-9 rad).
TEST(SiderealTime, MatchesMeeusExamples12aAnd12b) {
    EXPECT_NEAR(greenwichMeanSiderealTime(2446895.5), hmsToRadians(13, 10, 46.3668), 1e-8);
    EXPECT_NEAR(greenwichMeanSiderealTime(2446896.30625), hmsToRadians(8, 34, 57.0896), 1e-8);
}

// A dipole's field is B0 (a/r)^3 on its magnetic equator, along the axis toward the north
// geomagnetic pole, and twice that, pointing down, at its poles; B0 = sqrt(g10^2 + g11^2 +
// h11^2) = 29868.0 nT for IGRF-12 at 2015.0. Positions in J2000 at a non-zero GMST.
TEST(GeomagDP, DipoleMagnitudeAndDirectionAtTheEquatorAndThePole) {
    DipoleBench b("2015-01-01T00:00:00Z");
    // Without secular variation the coefficients are exactly the 2015.0 ones at any instant.
    for (const char* rate : {"GeomagDP.GeomagDP_P_G10Rate", "GeomagDP.GeomagDP_P_G11Rate",
                             "GeomagDP.GeomagDP_P_H11Rate"}) {
        ASSERT_TRUE(b.bench.execute(SteeringAction::Set, rate, "0"));
    }
    const double b0 = kDipole2015.norm();
    const double scale = std::pow(kA / kRadius, 3);
    const Eigen::Vector3d axis = kDipole2015.normalized();  // points to the southern pole
    const Eigen::AngleAxisd toJ2000 = b.earthToJ2000(0.0);

    const Eigen::Vector3d onEquator = kRadius * axis.unitOrthogonal();
    const Eigen::Vector3d equatorField = b.fieldAt(onEquator, 0.0);
    EXPECT_NEAR(equatorField.norm(), b0 * scale, 1e-12 * b0);
    EXPECT_LT((equatorField.normalized() - toJ2000 * -axis).norm(), 1e-12);  // northward

    const Eigen::Vector3d atNorthPole = -kRadius * axis;
    const Eigen::Vector3d poleField = b.fieldAt(atNorthPole, 0.1);
    EXPECT_NEAR(poleField.norm(), 2 * b0 * scale, 1e-12 * b0);
    EXPECT_LT((poleField.normalized() - b.earthToJ2000(0.1) * axis).norm(),
              1e-12);  // down, into the Earth
}

// The north geomagnetic pole of IGRF-12 at 2015.0 is at about 80.3 N, 72.6 W (NOAA NCEI,
// "Geomagnetic poles"): there the field is vertical and downward.
TEST(GeomagDP, FieldIsVerticalAtThePublishedGeomagneticPole) {
    DipoleBench b("2015-01-01T00:00:00Z");
    const double lat = 80.31 * kRadiansPerDegree;
    const double lon = -72.63 * kRadiansPerDegree;
    const Eigen::Vector3d up{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                             std::sin(lat)};
    const Eigen::Vector3d field = b.fieldAt(kRadius * up, 0.0);
    const Eigen::Vector3d upJ2000 = b.earthToJ2000(0.0) * up;
    const double tilt = std::atan2(field.cross(-upJ2000).norm(), field.dot(-upJ2000));
    EXPECT_LT(tilt, 0.1 * kRadiansPerDegree);
}

// Secular variation: IGRF-12's 2015-2020 rates carried to 2020.0 give B0 within 0.1 % of the
// definitive IGRF-13 value at 2020.0 (Alken et al. 2021: g10 -29404.8, g11 -1450.9, h11 4652.5 nT).
TEST(GeomagDP, SecularVariationPredictsIgrf13At2020) {
    DipoleBench b("2020-01-01T00:00:00Z");
    const double igrf13B0 = Eigen::Vector3d(-1450.9e-9, 4652.5e-9, -29404.8e-9).norm();
    const Eigen::Vector3d axis = kDipole2015.normalized();
    const Eigen::Vector3d field = b.fieldAt(kRadius * axis.unitOrthogonal(), 0.0);
    // Near, not on, the 2020 equator; the magnitude there is B0 (a/r)^3 to within 1e-4.
    EXPECT_NEAR(field.norm() / std::pow(kA / kRadius, 3), igrf13B0, 1e-3 * igrf13B0);
}

// The field rotates with the Earth: a J2000 position fixed for a quarter of a sidereal day is
// then 90 degrees west in Earth-fixed axes, and sees the field a point there sees.
TEST(GeomagDP, FollowsTheEarthRotationInJ2000) {
    const double quarterDay = std::round(6 * 3600.0 / 1.00273790935);  // s, to 1 s
    DipoleBench turning("2015-01-01T00:00:00Z", 1'000'000'000);
    turning.fieldAt({kRadius, 0, 0}, 0.0);
    ASSERT_TRUE(turning.bench.run(quarterDay));
    DipoleBench west("2015-01-01T00:00:00Z");
    west.fieldAt({0, -kRadius, 0}, 0.0);
    const Eigen::Vector3d expected = west.bench.vector("GeomagDP.GeomagDP_Y_Field_E");
    const Eigen::Vector3d earthFixed = turning.bench.vector("GeomagDP.GeomagDP_Y_Field_E");
    // 0.5 s of rounding is 4e-5 rad of Earth rotation, and the field turns up to twice as fast
    // as its point does along the equator (dipole geometry).
    EXPECT_LT((earthFixed - expected).norm(), 2e-4 * expected.norm());
    const Eigen::Vector3d j2000 = turning.bench.vector("GeomagDP.GeomagDP_Y_Field_J");
    EXPECT_LT((j2000 - turning.earthToJ2000(quarterDay) * earthFixed).norm(),
              1e-12 * expected.norm());
}

}  // namespace leme::models
