#pragma once
// Earth's shadow on a point, from the apparent discs of the Sun and the Earth seen from it.
// The umbra is the cone tangent to both spheres behind the Earth (Longo & Rickman 1995): inside
// it the Earth's disc covers the Sun's whole disc. The penumbra fraction is the covered part of
// the Sun's disc (two flat circles overlapping, as in Montenbruck & Gill, Satellite Orbits,
// section 3.4.2); it ignores limb darkening and the atmosphere.

#include <Eigen/Core>

namespace leme::models {

struct EarthShadow {
    bool umbra = false;   // Sun fully hidden
    double fraction = 0;  // of the Sun's disc hidden: 0 lit, 1 umbra, between in penumbra
};

// Positions from the Earth centre, m, in any one inertial frame.
EarthShadow earthShadow(const Eigen::Vector3d& sunPosition, const Eigen::Vector3d& position,
                        double earthRadius, double sunRadius);

}  // namespace leme::models
