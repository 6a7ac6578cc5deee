#include "models/environment/precession.h"

#include <Eigen/Geometry>

#include "models/environment/astro_constants.h"

namespace leme::models {

Eigen::Matrix3d precessionJ2000ToOfDate(double jdTt) {
    const double t = (jdTt - kJulianDateJ2000) / kDaysPerJulianCentury;
    const double zeta = (2306.2181 + (0.30188 + 0.017998 * t) * t) * t * kRadiansPerArcsecond;
    const double z = (2306.2181 + (1.09468 + 0.018203 * t) * t) * t * kRadiansPerArcsecond;
    const double theta = (2004.3109 - (0.42665 + 0.041833 * t) * t) * t * kRadiansPerArcsecond;
    // P = R3(-z) R2(theta) R3(-zeta) in frame rotations; an Eigen AngleAxis turns the vector, so
    // each frame rotation by a is AngleAxis(-a).
    using Eigen::AngleAxisd;
    using Eigen::Vector3d;
    return (AngleAxisd(z, Vector3d::UnitZ()) * AngleAxisd(-theta, Vector3d::UnitY()) *
            AngleAxisd(zeta, Vector3d::UnitZ()))
        .toRotationMatrix();
}

}  // namespace leme::models
