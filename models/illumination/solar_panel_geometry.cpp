#include "models/illumination/solar_panel_geometry.h"

#include <cmath>

namespace leme::models {

Eigen::Vector3d SolarPanelGeometry::normal() const {
    return {std::cos(angle), 0.0, -std::sin(angle)};
}

Eigen::Vector3d SolarPanelGeometry::heightAxis() const {
    return {std::sin(angle), 0.0, std::cos(angle)};
}

bool SolarPanelGeometry::blocksRay(const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction) const {
    // The wing's plane contains the Y axis, so it passes through the body origin: n·x = 0.
    const Eigen::Vector3d n = normal();
    const double approach = n.dot(direction);
    if (std::abs(approach) < 1e-12) return false;  // ray parallel to the wing
    const double distance = -n.dot(origin) / approach;
    if (distance <= 0.0) return false;  // the wing is behind the sensor, seen from the Sun
    const Eigen::Vector3d hit = origin + distance * direction;
    const double alongSide = (side < 0 ? -1.0 : 1.0) * hit.y();
    const double alongHeight = heightAxis().dot(hit);
    return alongSide >= offset && alongSide <= offset + width &&
           std::abs(alongHeight) <= 0.5 * height;
}

}  // namespace leme::models
