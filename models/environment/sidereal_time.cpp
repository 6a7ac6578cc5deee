#include "models/environment/sidereal_time.h"

#include <cmath>

#include "models/environment/astro_constants.h"

namespace leme::models {

double greenwichMeanSiderealTime(double jdUt1) {
    const double days = jdUt1 - kJulianDateJ2000;
    const double t = days / kDaysPerJulianCentury;
    // 360.98564736629 deg/day applied to whole days is 360 deg (dropped, exactly) plus
    // 0.98564736629 deg; splitting the count keeps the full turns from costing precision.
    const double wholeDays = std::floor(days);
    const double fraction = days - wholeDays;
    const double degrees = 280.46061837 + 0.98564736629 * wholeDays + 360.98564736629 * fraction +
                           0.000387933 * t * t - t * t * t / 38710000.0;
    double angle = std::fmod(degrees, 360.0) * kRadiansPerDegree;
    if (angle < 0.0) angle += 2.0 * kPi;
    return angle;
}

}  // namespace leme::models
