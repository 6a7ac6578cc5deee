#include "models/environment/shadow_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "models/environment/astro_constants.h"

namespace leme::models {

namespace {
// The angle between two vectors, accurate at small and large angles alike.
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

double clampedAcos(double x) { return std::acos(std::clamp(x, -1.0, 1.0)); }
}  // namespace

EarthShadow earthShadow(const Eigen::Vector3d& sunPosition, const Eigen::Vector3d& position,
                        double earthRadius, double sunRadius) {
    const Eigen::Vector3d toSun = sunPosition - position;
    const Eigen::Vector3d toEarth = -position;
    const double earthDistance = toEarth.norm();
    EarthShadow shadow;
    if (earthDistance <= earthRadius) {  // at or under the surface: no sunlight reaches it
        shadow.umbra = true;
        shadow.fraction = 1.0;
        return shadow;
    }
    const double sunDisc = std::asin(std::min(1.0, sunRadius / toSun.norm()));  // a
    const double earthDisc = std::asin(earthRadius / earthDistance);            // b
    const double separation = angleBetween(toSun, toEarth);                     // c

    if (separation >= sunDisc + earthDisc) return shadow;  // discs apart: lit
    if (separation <= earthDisc - sunDisc) {               // Sun's disc inside Earth's: umbra
        shadow.umbra = true;
        shadow.fraction = 1.0;
        return shadow;
    }
    if (separation <= sunDisc - earthDisc) {  // Earth's disc inside Sun's: annular (antumbra)
        shadow.fraction = (earthDisc * earthDisc) / (sunDisc * sunDisc);
        return shadow;
    }
    // Partial overlap: the lens-shaped area common to both discs.
    const double a2 = sunDisc * sunDisc;
    const double b2 = earthDisc * earthDisc;
    const double c = separation;
    const double x = (c * c + a2 - b2) / (2.0 * c);         // from the Sun's centre to the chord
    const double y = std::sqrt(std::max(0.0, a2 - x * x));  // half the chord
    const double area =
        a2 * clampedAcos(x / sunDisc) + b2 * clampedAcos((c - x) / earthDisc) - c * y;
    shadow.fraction = std::clamp(area / (kPi * a2), 0.0, 1.0);
    return shadow;
}

}  // namespace leme::models
