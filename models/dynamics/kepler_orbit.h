#pragma once
// Two-body (Keplerian) orbit mechanics for elliptic orbits: classical elements to the J2000
// state vector (Curtis, Orbital Mechanics for Engineering Students, Algorithm 4.5), Kepler's
// equation by Newton's method, and exact propagation of a state vector by the Lagrange f and g
// coefficients in the eccentric-anomaly difference (Battin 1999, sec. 4.7; Vallado, Fundamentals
// of Astrodynamics, sec. 2.3). The f-and-g form has no singularity for circular or equatorial
// orbits, which the element form has.

#include <Eigen/Core>

namespace leme::models {

inline constexpr double kEarthGravitationalParameter = 3.986004418e14;  // m^3/s^2 (WGS-84)

struct KeplerianElements {
    double semiMajorAxis = 0.0;      // m
    double eccentricity = 0.0;       // 0 <= e < 1
    double inclination = 0.0;        // rad
    double raan = 0.0;               // right ascension of the ascending node, rad
    double argumentOfPerigee = 0.0;  // rad
    double meanAnomaly = 0.0;        // rad
};

struct OrbitState {
    Eigen::Vector3d position;  // m
    Eigen::Vector3d velocity;  // m/s
};

inline constexpr double kKeplerTolerance = 1e-12;  // rad, on the Newton correction

// The eccentric anomaly E of M = E - e sin E, by Newton's method to kKeplerTolerance.
// Solved for M reduced to (-pi, pi]; E is returned in the same revolution as M.
// Throws if e is outside [0, 1).
double solveKeplerEquation(double meanAnomaly, double eccentricity);

OrbitState elementsToState(const KeplerianElements& elements, double mu);

// The state dt seconds later on the same two-body orbit. Throws if the orbit is not elliptic.
OrbitState propagateTwoBody(const OrbitState& state, double dt, double mu);

// v^2/2 - mu/r, J/kg.
double specificOrbitalEnergy(const OrbitState& state, double mu);

}  // namespace leme::models
