#pragma once
// Greenwich mean sidereal time, IAU 1982 (Aoki et al. 1982), in the form of Meeus,
// Astronomical Algorithms, 2nd ed., eq. 12.4.

namespace leme::models {

// GMST in radians, in [0, 2 pi), for a Julian date in UT1. Leme takes UT1 = UTC (|UT1 - UTC|
// < 0.9 s, i.e. under 4e-3 degrees of Earth rotation).
double greenwichMeanSiderealTime(double jdUt1);

}  // namespace leme::models
