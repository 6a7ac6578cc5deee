#pragma once
// Conversions between the kernel's Eigen fields and the flight core's plain C structs, so the
// wrappers stay thin and the algorithms never see a kernel type.

#include <Eigen/Geometry>

#include "models/obc/flight/flight_types.h"

namespace leme::models {

inline flight_real toFlight(double value) { return static_cast<flight_real>(value); }

inline flight_vec3 toFlight(const Eigen::Vector3d& v) {
    return {toFlight(v.x()), toFlight(v.y()), toFlight(v.z())};
}

inline flight_quat toFlight(const Eigen::Quaterniond& q) {
    return {toFlight(q.x()), toFlight(q.y()), toFlight(q.z()), toFlight(q.w())};
}

inline Eigen::Vector3d toEigen(const flight_vec3& v) {
    return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

inline Eigen::Quaterniond toEigen(const flight_quat& q) {
    return {static_cast<double>(q.w), static_cast<double>(q.x), static_cast<double>(q.y),
            static_cast<double>(q.z)};
}

}  // namespace leme::models
