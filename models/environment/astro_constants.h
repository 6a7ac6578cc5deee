#pragma once
// Constants shared by the environment models, SI units.

namespace leme::models {

inline constexpr double kAstronomicalUnit = 1.495978707e11;  // m, IAU 2012 Resolution B2
inline constexpr double kEarthEquatorialRadius = 6378137.0;  // m, WGS-84
inline constexpr double kSunRadius = 6.957e8;                // m, IAU 2015 nominal solar radius
inline constexpr double kJulianDateJ2000 = 2451545.0;        // 2000-01-01T12:00:00 TT
inline constexpr double kDaysPerJulianCentury = 36525.0;
inline constexpr double kDaysPerJulianYear = 365.25;
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadiansPerDegree = kPi / 180.0;
inline constexpr double kRadiansPerArcsecond = kRadiansPerDegree / 3600.0;

}  // namespace leme::models
