// The Sun model (Michalsky 1988, the Astronomical Almanac's low-precision formulae) against
// published positions, and the IAU 1976 precession it uses to go from of-date to J2000.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "models/environment/astro_constants.h"
#include "models/environment/precession.h"
#include "models/environment/solar_ephemeris.h"
#include "models/environment/sun.h"
#include "tests/models/environment/environment_bench.h"

namespace leme::models {

namespace {

constexpr double kDegree = kRadiansPerDegree;
// The Almanac states 0.01 degree for this algorithm over 1950-2050.
constexpr double kDirectionTolerance = 0.01 * kDegree;

double hmsToRadians(double h, double m, double s) { return (h + m / 60 + s / 3600) * 15 * kDegree; }
double dmsToRadians(double d, double m, double s) {
    const double sign = d < 0 ? -1.0 : 1.0;
    return sign * (std::abs(d) + m / 60 + s / 3600) * kDegree;
}
Eigen::Vector3d unitFromRaDec(double ra, double dec) {
    return {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
}
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}
// Mean obliquity of the ecliptic, IAU 1980 (Meeus, Astronomical Algorithms, eq. 22.2).
double meanObliquity(double jdTt) {
    const double t = (jdTt - kJulianDateJ2000) / kDaysPerJulianCentury;
    return dmsToRadians(23, 26, 21.448 - 46.8150 * t - 0.00059 * t * t + 0.001813 * t * t * t);
}
// The Sun model's J2000 output, turned to the mean equator and equinox of date for comparison
// with of-date references.
Eigen::Vector3d sunOfDateFromModel(const std::string& epochUtc) {
    testing::EnvironmentBench bench;
    bench.add<Sun>("Sun");
    bench.start({}, 1'000'000'000, epochUtc);
    EXPECT_TRUE(bench.run(0.0));
    const double jdTt = bench.sim.timeKeeper().julianDateTt();
    return precessionJ2000ToOfDate(jdTt) * bench.vector("Sun.Sun_Y_Direction_J");
}

}  // namespace

// Meeus, Astronomical Algorithms (2nd ed.), example 25.a: 1992 October 13.0 TD (JDE 2448908.5),
// apparent RA 13h13m31.4s, Dec -7 deg 47' 06" (of date); example 25.b (VSOP87): R = 0.99760775 AU.
TEST(SunEphemeris, MatchesMeeusExample25a) {
    const SolarPositionOfDate sun = michalskySunOfDate(2448908.5);
    const Eigen::Vector3d expected =
        unitFromRaDec(hmsToRadians(13, 13, 31.4), dmsToRadians(-7, 47, 6));
    EXPECT_LT(angleBetween(sun.direction, expected), kDirectionTolerance);
    EXPECT_NEAR(sun.rightAscension, hmsToRadians(13, 13, 31.4), kDirectionTolerance);
    EXPECT_NEAR(sun.declination, dmsToRadians(-7, 47, 6), kDirectionTolerance);
    EXPECT_NEAR(sun.distance / kAstronomicalUnit, 0.99760775, 1e-4);
}

// Meeus, Astronomical Algorithms, example 27.a: June solstice 1962 at JDE 2437837.39245
// (1962 June 21 21h25m08s TD): apparent longitude 90 deg, so RA 6h and Dec = the obliquity.
TEST(SunEphemeris, MatchesTheJuneSolsticeOf1962) {
    const double jde = 2437837.39245;
    const SolarPositionOfDate sun = michalskySunOfDate(jde);
    const Eigen::Vector3d expected = unitFromRaDec(90 * kDegree, meanObliquity(jde));
    EXPECT_LT(angleBetween(sun.direction, expected), kDirectionTolerance);
}

// Equinoxes and solstices of 2000 and 2014 in UTC (US Naval Observatory, Astronomical
// Applications Dept., "Earth's Seasons"): the apparent Sun of date is at RA 0h/6h/12h/18h and
// Dec 0 or +-obliquity. The instants are rounded to the minute (< 0.0007 deg of solar motion).
// Run through the model (UTC epoch -> TT -> J2000 output), then precessed back to of-date.
TEST(Sun, MatchesEquinoxesAndSolsticesOf2000And2014) {
    struct Season {
        const char* utc;
        double rightAscensionDeg;
        int declinationSign;
    };
    const Season seasons[] = {
        {"2000-03-20T07:35:00Z", 0, 0},   {"2000-06-21T01:48:00Z", 90, 1},
        {"2000-09-22T17:27:00Z", 180, 0}, {"2000-12-21T13:37:00Z", 270, -1},
        {"2014-03-20T16:57:00Z", 0, 0},   {"2014-06-21T10:51:00Z", 90, 1},
        {"2014-09-23T02:29:00Z", 180, 0}, {"2014-12-21T23:03:00Z", 270, -1},
    };
    for (const Season& s : seasons) {
        const Eigen::Vector3d ofDate = sunOfDateFromModel(s.utc);
        const double jdTt = julianDateTt(*parseUtc(s.utc));
        const Eigen::Vector3d expected =
            unitFromRaDec(s.rightAscensionDeg * kDegree, s.declinationSign * meanObliquity(jdTt));
        EXPECT_LT(angleBetween(ofDate, expected), kDirectionTolerance) << s.utc;
    }
}

// Cross-check over 1950-2050 against an independent algorithm of the same class: Meeus,
// Astronomical Algorithms, chapter 25 "low accuracy" (eqs. 25.2-25.8, with the nutation and
// aberration corrections of p. 164), also good to 0.01 deg. Each month from 1950 to 2050.
TEST(SunEphemeris, AgreesWithMeeusChapter25From1950To2050) {
    for (double jd = 2433282.5; jd < 2469807.5; jd += 30.4375) {
        const double t = (jd - kJulianDateJ2000) / kDaysPerJulianCentury;
        const double l0 = 280.46646 + 36000.76983 * t + 0.0003032 * t * t;
        const double m = (357.52911 + 35999.05029 * t - 0.0001537 * t * t) * kDegree;
        const double e = 0.016708634 - 0.000042037 * t - 0.0000001267 * t * t;
        const double c = (1.914602 - 0.004817 * t - 0.000014 * t * t) * std::sin(m) +
                         (0.019993 - 0.000101 * t) * std::sin(2 * m) + 0.000289 * std::sin(3 * m);
        const double trueAnomaly = m + c * kDegree;
        const double r = 1.000001018 * (1 - e * e) / (1 + e * std::cos(trueAnomaly));
        const double omega = (125.04 - 1934.136 * t) * kDegree;
        const double lambda = (l0 + c - 0.00569 - 0.00478 * std::sin(omega)) * kDegree;
        const double epsilon = meanObliquity(jd) + 0.00256 * kDegree * std::cos(omega);
        const Eigen::Vector3d expected{std::cos(lambda), std::cos(epsilon) * std::sin(lambda),
                                       std::sin(epsilon) * std::sin(lambda)};

        const SolarPositionOfDate sun = michalskySunOfDate(jd);
        EXPECT_LT(angleBetween(sun.direction, expected), kDirectionTolerance) << "JD " << jd;
        EXPECT_NEAR(sun.distance / kAstronomicalUnit, r, 1e-4) << "JD " << jd;
    }
}

// Meeus, Astronomical Algorithms, example 21.b (rigorous IAU 1976 precession): theta Persei,
// J2000 position with proper motion to the date, RA 2h44m12.975s, Dec +49 13' 39.90", precessed
// to 2028 November 13.19 TD (JDE 2462088.69): RA 2h46m11.331s, Dec +49 20' 54.54".
TEST(Precession, MatchesMeeusExample21b) {
    const Eigen::Vector3d j2000 =
        unitFromRaDec(hmsToRadians(2, 44, 12.975), dmsToRadians(49, 13, 39.90));
    const Eigen::Vector3d expected =
        unitFromRaDec(hmsToRadians(2, 46, 11.331), dmsToRadians(49, 20, 54.54));
    const Eigen::Vector3d ofDate = precessionJ2000ToOfDate(2462088.69) * j2000;
    EXPECT_LT(angleBetween(ofDate, expected), 0.05 * kRadiansPerArcsecond);
}

// At J2000.0 the two frames coincide; the matrix is a rotation at any date.
TEST(Precession, IsIdentityAtJ2000AndOrthonormal) {
    EXPECT_TRUE(precessionJ2000ToOfDate(kJulianDateJ2000).isIdentity(1e-15));
    const Eigen::Matrix3d p = precessionJ2000ToOfDate(2469807.5);
    EXPECT_TRUE((p * p.transpose()).isIdentity(1e-14));
    EXPECT_NEAR(p.determinant(), 1.0, 1e-14);
}

// "The events at t bring the model to t": after a day of 60 s steps from the epoch the output is
// the ephemeris at epoch + 1 day (86400 SI seconds, no leap second that day), in metres.
TEST(Sun, OutputIsTheEphemerisAtTheCurrentTime) {
    testing::EnvironmentBench bench;
    bench.add<Sun>("Sun");
    bench.start({}, 60'000'000'000, "2014-03-20T12:00:00Z");
    ASSERT_TRUE(bench.run(86400.0));
    const double jdTt = julianDateTt(*parseUtc("2014-03-21T12:00:00Z"));
    const Eigen::Vector3d expected = michalskySunJ2000(jdTt);
    const Eigen::Vector3d position = bench.vector("Sun.Sun_Y_Position_J");
    EXPECT_LT((position - expected).norm(), 1.0);
    EXPECT_NEAR(bench.value("Sun.Sun_Y_Distance"), expected.norm(), 1.0);
    EXPECT_NEAR(bench.value("Sun.Sun_Y_DistanceAu"), expected.norm() / kAstronomicalUnit, 1e-12);
    EXPECT_NEAR(bench.vector("Sun.Sun_Y_Direction_J").norm(), 1.0, 1e-15);
    // A day after the March equinox the Sun is about 1 degree past RA 0 and north of the equator.
    EXPECT_GT(position.y(), 0.0);
    EXPECT_GT(position.z(), 0.0);
}

}  // namespace leme::models
