#pragma once
// Precession of the mean equator and equinox, IAU 1976 (Lieske et al. 1977, A&A 58, 1), as
// given in Meeus, Astronomical Algorithms, 2nd ed., eq. 21.3 with the J2000 starting epoch.

#include <Eigen/Core>

namespace leme::models {

// Rotates a vector from the mean equator/equinox of J2000 to the mean equator/equinox of the
// date jdTt (Julian date, TT). Its transpose goes back from of-date to J2000.
Eigen::Matrix3d precessionJ2000ToOfDate(double jdTt);

}  // namespace leme::models
