#include "models/environment/solar_ephemeris.h"

#include <cmath>

#include "models/environment/astro_constants.h"
#include "models/environment/precession.h"

namespace leme::models {

namespace {
double wrapDegrees(double degrees) {
    const double wrapped = std::fmod(degrees, 360.0);
    return wrapped < 0.0 ? wrapped + 360.0 : wrapped;
}
}  // namespace

SolarPositionOfDate michalskySunOfDate(double jdTt) {
    const double n = jdTt - kJulianDateJ2000;                           // days from J2000.0
    const double meanLongitude = wrapDegrees(280.460 + 0.9856474 * n);  // includes aberration
    const double meanAnomaly = wrapDegrees(357.528 + 0.9856003 * n) * kRadiansPerDegree;
    const double eclipticLongitude =
        (meanLongitude + 1.915 * std::sin(meanAnomaly) + 0.020 * std::sin(2.0 * meanAnomaly)) *
        kRadiansPerDegree;
    const double obliquity = (23.439 - 0.0000004 * n) * kRadiansPerDegree;
    const double distanceAu =
        1.00014 - 0.01671 * std::cos(meanAnomaly) - 0.00014 * std::cos(2.0 * meanAnomaly);

    SolarPositionOfDate sun;
    // The Sun is on the ecliptic (latitude below 1.2 arcsec): turn (cos l, sin l, 0) about the
    // equinox line by the obliquity.
    sun.direction = {std::cos(eclipticLongitude), std::cos(obliquity) * std::sin(eclipticLongitude),
                     std::sin(obliquity) * std::sin(eclipticLongitude)};
    double rightAscension = std::atan2(sun.direction.y(), sun.direction.x());
    if (rightAscension < 0.0) rightAscension += 2.0 * kPi;
    sun.rightAscension = rightAscension;
    sun.declination = std::asin(sun.direction.z());
    sun.distance = distanceAu * kAstronomicalUnit;
    return sun;
}

Eigen::Vector3d michalskySunJ2000(double jdTt) {
    const SolarPositionOfDate sun = michalskySunOfDate(jdTt);
    return precessionJ2000ToOfDate(jdTt).transpose() * (sun.distance * sun.direction);
}

}  // namespace leme::models
