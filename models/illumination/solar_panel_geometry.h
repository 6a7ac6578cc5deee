#pragma once
// The rectangle of one solar array wing in the body frame, shared by the SAG model (its normal and
// current) and the CSS assembly (the shadow the wing casts on the sensors).
//
// Convention (body frame B, origin at the centre of the platform cube): the wing turns about the
// body Y axis through the origin. At angle a its normal is Ry(a)·X = (cos a, 0, -sin a) and its
// in-plane "height" direction is Ry(a)·Z = (sin a, 0, cos a). The wing spans, along Y,
// side·[offset, offset + width] and, along the height direction, [-height/2, +height/2].

#include <Eigen/Core>

namespace leme::models {

struct SolarPanelGeometry {
    double angle = 0.0;   // rad, about +Y
    double offset = 0.7;  // m, from the body centre to the inner edge, along side·Y
    double width = 1.0;   // m, along Y
    double height = 1.5;  // m, perpendicular to Y in the wing plane
    int side = 1;         // +1: the wing on +Y; -1: on -Y

    Eigen::Vector3d normal() const;
    Eigen::Vector3d heightAxis() const;
    // True when the ray from `origin` along `direction` (towards the Sun) crosses the wing in
    // front of the origin.
    bool blocksRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;
};

}  // namespace leme::models
