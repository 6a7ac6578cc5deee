#pragma once

// The Sun seen from the Earth's centre, from the low-precision formulas of The Astronomical
// Almanac (section C, "Low precision formulas for the Sun": 0.01 degree in position between 1950
// and 2050). Good enough to steer a scenario's Sun by date; the kernel's ephemeris stays the
// reference for the simulation itself.

#include <QDateTime>

#include "steering_value.h"

namespace leme::widgets {

inline constexpr double kAstronomicalUnit = 1.495978707e11;  // m (IAU 2012)
inline constexpr double kSolarConstant = 1361.0;             // W/m^2 at 1 AU (Kopp & Lean 2011)

struct SunState {
    double declination = 0.0;     ///< radians
    double rightAscension = 0.0;  ///< radians
    double equationOfTime = 0.0;  ///< minutes, apparent minus mean solar time
    double distance = 0.0;        ///< AU
    Vec3 direction{};             ///< unit vector, mean equator and equinox of date
};

/// The Sun at a UTC instant.
SunState sunAt(const QDateTime& utc);

/// Julian date of a UTC instant (UTC is used for UT1 and TT: well inside the formula's accuracy).
double julianDate(const QDateTime& utc);

/// Solar irradiance (W/m^2) at a distance from the Sun in metres.
double irradianceAtDistance(double metres);

/// The distance from the Sun (m) where the irradiance is `wattsPerSquareMetre`.
double distanceForIrradiance(double wattsPerSquareMetre);

}  // namespace leme::widgets
