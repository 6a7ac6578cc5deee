#include "sun_ephemeris.h"

#include "vector_math.h"

namespace leme::widgets {

double julianDate(const QDateTime& utc) {
    return 2440587.5 + static_cast<double>(utc.toMSecsSinceEpoch()) / 86400000.0;
}

SunState sunAt(const QDateTime& utc) {
    const double n = julianDate(utc) - 2451545.0;  // days from J2000.0
    const double meanLongitude = radians(280.460 + 0.9856474 * n);
    const double meanAnomaly = radians(357.528 + 0.9856003 * n);
    const double eclipticLongitude = meanLongitude + radians(1.915 * std::sin(meanAnomaly) +
                                                             0.020 * std::sin(2.0 * meanAnomaly));
    const double obliquity = radians(23.439 - 0.0000004 * n);

    SunState sun;
    sun.direction = {std::cos(eclipticLongitude), std::cos(obliquity) * std::sin(eclipticLongitude),
                     std::sin(obliquity) * std::sin(eclipticLongitude)};
    sun.rightAscension = std::atan2(sun.direction[1], sun.direction[0]);
    sun.declination = std::asin(sun.direction[2]);
    sun.distance =
        1.00014 - 0.01671 * std::cos(meanAnomaly) - 0.00014 * std::cos(2.0 * meanAnomaly);
    // Mean minus apparent right ascension, 4 minutes of time per degree.
    const double hourAngleLead =
        std::remainder(meanLongitude - sun.rightAscension, 2.0 * std::numbers::pi);
    sun.equationOfTime = 4.0 * degrees(hourAngleLead);
    return sun;
}

double irradianceAtDistance(double metres) {
    const double au = metres / kAstronomicalUnit;
    return kSolarConstant / (au * au);
}

double distanceForIrradiance(double wattsPerSquareMetre) {
    return kAstronomicalUnit * std::sqrt(kSolarConstant / wattsPerSquareMetre);
}

}  // namespace leme::widgets
