#pragma once

// Quaternions stored x, y, z, w. A quaternion q maps body axes to the reference frame:
// v_ref = q * v_body * q^-1, and the Euler 3-2-1 sequence is yaw about Z, then pitch about the
// new Y, then roll about the new X (q = qz(yaw) * qy(pitch) * qx(roll)).

#include <limits>

#include "vector_math.h"

namespace leme::widgets {

struct Euler321 {
    double yaw = 0.0;    ///< radians, about Z
    double pitch = 0.0;  ///< radians, about the once-rotated Y
    double roll = 0.0;   ///< radians, about the twice-rotated X
};

inline constexpr Quat kIdentityQuat{0.0, 0.0, 0.0, 1.0};

inline Quat multiply(const Quat& a, const Quat& b) {
    const auto [ax, ay, az, aw] = a;
    const auto [bx, by, bz, bw] = b;
    return {aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz};
}

/// q / |q|, or the identity when q is zero (a zero quaternion is no rotation at all). A
/// quaternion already of unit length to rounding is kept as is, so a field's value round-trips.
inline Quat normalized(const Quat& q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n < 1e-300) return kIdentityQuat;
    if (std::abs(n - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon()) return q;
    return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

inline Quat fromAxisAngle(const Vec3& axis, double angle) {
    const Vec3 u = normalized(axis);
    const double s = std::sin(angle / 2.0);
    return {s * u[0], s * u[1], s * u[2], std::cos(angle / 2.0)};
}

inline Vec3 rotate(const Quat& q, const Vec3& v) {
    const Vec3 u{q[0], q[1], q[2]};
    const Vec3 t = 2.0 * cross(u, v);
    return v + q[3] * t + cross(u, t);
}

inline Quat fromEuler321(const Euler321& e) {
    return multiply(multiply(fromAxisAngle({0, 0, 1}, e.yaw), fromAxisAngle({0, 1, 0}, e.pitch)),
                    fromAxisAngle({1, 0, 0}, e.roll));
}

inline Euler321 toEuler321(const Quat& quaternion) {
    const auto [x, y, z, w] = normalized(quaternion);
    return {std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)),
            std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0)),
            std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))};
}

}  // namespace leme::widgets
