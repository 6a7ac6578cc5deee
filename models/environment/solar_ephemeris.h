#pragma once
// The Sun's geocentric position by the Astronomical Almanac's low-precision formulae
// (Michalsky 1988, Solar Energy 40(3), 227; Astronomical Almanac section C "Sun, low precision"):
// 0.01 degree in right ascension and declination and about 1e-4 AU in distance over 1950-2050.

#include <Eigen/Core>

namespace leme::models {

struct SolarPositionOfDate {
    double rightAscension = 0.0;  // rad, [0, 2 pi), apparent, equator and equinox of date
    double declination = 0.0;     // rad
    double distance = 0.0;        // m, Earth centre to Sun centre
    Eigen::Vector3d direction{1.0, 0.0, 0.0};  // unit vector, equator and equinox of date
};

SolarPositionOfDate michalskySunOfDate(double jdTt);

// The same position referred to the mean equator and equinox of J2000 (m): the of-date result
// precessed back with IAU 1976 (nutation, below 0.005 degrees, is inside the algorithm's error).
Eigen::Vector3d michalskySunJ2000(double jdTt);

}  // namespace leme::models
