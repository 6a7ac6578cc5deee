#pragma once

// The six classical orbital elements, SI units and radians, and the two-body relations the
// orbital-elements widget draws with.

#include <QMetaType>
#include <array>

namespace leme::widgets {

inline constexpr double kEarthRadius = 6378137.0;  // m, WGS-84 equatorial

struct KeplerianElements {
    double semiMajorAxis = 7000e3;  ///< m
    double eccentricity = 0.001;
    double inclination = 0.0;                    ///< rad, [0, pi]
    double rightAscensionOfAscendingNode = 0.0;  ///< rad, [0, 2 pi)
    double argumentOfPerigee = 0.0;              ///< rad, [0, 2 pi)
    double meanAnomaly = 0.0;                    ///< rad, [0, 2 pi)

    /// a, e, i, RAAN, argument of perigee, mean anomaly: the order of a 6-element field.
    std::array<double, 6> toArray() const;
    static KeplerianElements fromArray(const std::array<double, 6>& values);

    bool operator==(const KeplerianElements&) const = default;
};

/// Solves Kepler's equation M = E - e sin E for the eccentric anomaly, then the true anomaly.
double trueAnomalyFromMean(double meanAnomaly, double eccentricity);

/// Orbit radius (m) at a true anomaly.
double orbitRadius(const KeplerianElements& elements, double trueAnomaly);

/// An angle brought into [0, 2 pi).
double wrapTwoPi(double angle);

}  // namespace leme::widgets

Q_DECLARE_METATYPE(leme::widgets::KeplerianElements)
