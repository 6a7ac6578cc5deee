#pragma once

// Small double-precision vector and quaternion helpers for the widgets (no Eigen: the widgets
// library stays independent of the kernel and its dependencies).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "steering_value.h"

namespace leme::widgets {

inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

inline double degrees(double radians) { return radians * kDegreesPerRadian; }
inline double radians(double degreesValue) { return degreesValue / kDegreesPerRadian; }

inline Vec3 operator+(const Vec3& a, const Vec3& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

/// a / |a|, or `fallback` when a is (nearly) zero.
inline Vec3 normalized(const Vec3& a, const Vec3& fallback = {1.0, 0.0, 0.0}) {
    const double n = norm(a);
    return n > 1e-300 ? (1.0 / n) * a : fallback;
}

/// Unit vector from azimuth (from +X towards +Y) and elevation (towards +Z), in radians.
inline Vec3 directionFromAngles(double azimuth, double elevation) {
    return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
            std::sin(elevation)};
}
inline double azimuthOf(const Vec3& d) { return std::atan2(d[1], d[0]); }
inline double elevationOf(const Vec3& d) {
    return std::asin(std::clamp(normalized(d)[2], -1.0, 1.0));
}

}  // namespace leme::widgets
