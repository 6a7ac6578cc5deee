#include "models/dynamics/kepler_orbit.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace leme::models {

namespace {

constexpr int kMaxNewtonIterations = 50;

// Reduces an angle to (-pi, pi], so Newton starts near its root for any number of revolutions.
double wrapAngle(double angle) {
    const double twoPi = 2.0 * std::numbers::pi;
    double wrapped = std::remainder(angle, twoPi);
    if (wrapped <= -std::numbers::pi) wrapped += twoPi;
    return wrapped;
}

}  // namespace

double solveKeplerEquation(double meanAnomaly, double eccentricity) {
    if (!(eccentricity >= 0.0 && eccentricity < 1.0))
        throw std::invalid_argument("Kepler's equation: eccentricity " +
                                    std::to_string(eccentricity) + " is not in [0, 1)");
    const double m = wrapAngle(meanAnomaly);
    // Start at M, or at pi for very eccentric orbits where Newton from M can overshoot.
    double e = m;
    if (eccentricity >= 0.8 && m != 0.0) e = std::copysign(std::numbers::pi, m);
    for (int i = 0; i < kMaxNewtonIterations; ++i) {
        const double correction =
            (e - eccentricity * std::sin(e) - m) / (1.0 - eccentricity * std::cos(e));
        e -= correction;
        if (std::abs(correction) < kKeplerTolerance) return e + (meanAnomaly - m);
    }
    throw std::runtime_error("Kepler's equation did not converge");
}

OrbitState elementsToState(const KeplerianElements& el, double mu) {
    if (!(el.semiMajorAxis > 0.0))
        throw std::invalid_argument("orbit: the semi-major axis must be positive");
    const double e = el.eccentricity;
    const double eccentricAnomaly = solveKeplerEquation(el.meanAnomaly, e);
    const double trueAnomaly = std::atan2(std::sqrt(1.0 - e * e) * std::sin(eccentricAnomaly),
                                          std::cos(eccentricAnomaly) - e);
    const double p = el.semiMajorAxis * (1.0 - e * e);  // semi-latus rectum, m
    const double c = std::cos(trueAnomaly);
    const double s = std::sin(trueAnomaly);
    // Perifocal frame: P towards perigee, Q 90 degrees ahead in the orbit plane.
    const Eigen::Vector3d positionPqw = p / (1.0 + e * c) * Eigen::Vector3d(c, s, 0.0);
    const Eigen::Vector3d velocityPqw = std::sqrt(mu / p) * Eigen::Vector3d(-s, e + c, 0.0);
    // Perifocal to J2000: R3(-RAAN) R1(-i) R3(-argument of perigee).
    const Eigen::Matrix3d toInertial =
        (Eigen::AngleAxisd(el.raan, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(el.inclination, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(el.argumentOfPerigee, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    return {toInertial * positionPqw, toInertial * velocityPqw};
}

OrbitState propagateTwoBody(const OrbitState& state, double dt, double mu) {
    const Eigen::Vector3d& r0v = state.position;
    const Eigen::Vector3d& v0v = state.velocity;
    const double r0 = r0v.norm();
    if (!(r0 > 0.0)) throw std::runtime_error("orbit: the position is zero");
    const double energy = specificOrbitalEnergy(state, mu);
    if (!(energy < 0.0))
        throw std::runtime_error("orbit: not elliptic (specific energy " + std::to_string(energy) +
                                 " J/kg); only elliptic orbits propagate");
    const double a = -mu / (2.0 * energy);
    const double sqrtA = std::sqrt(a);
    const double sigma0 = r0v.dot(v0v) / std::sqrt(mu);  // e sqrt(a) sin E0
    const double meanMotion = std::sqrt(mu / (a * a * a));
    // Kepler's equation in the difference dE = E - E0:
    //   n dt = dE - (1 - r0/a) sin dE + sigma0/sqrt(a) (1 - cos dE); its derivative is r/a > 0.
    const double ecosE0 = 1.0 - r0 / a;
    const double esinE0 = sigma0 / sqrtA;
    const double target = meanMotion * dt;
    // Whole revolutions are exact; Newton only resolves the remainder.
    const double twoPi = 2.0 * std::numbers::pi;
    const double revolutions = std::round(target / twoPi) * twoPi;
    const double remainder = target - revolutions;
    double dE = remainder;
    bool converged = false;
    for (int i = 0; i < kMaxNewtonIterations && !converged; ++i) {
        const double sinDE = std::sin(dE);
        const double cosDE = std::cos(dE);
        const double f = dE - ecosE0 * sinDE + esinE0 * (1.0 - cosDE) - remainder;
        const double slope = 1.0 - ecosE0 * cosDE + esinE0 * sinDE;
        const double correction = f / slope;
        dE -= correction;
        converged = std::abs(correction) < kKeplerTolerance;
    }
    if (!converged) throw std::runtime_error("orbit: Kepler's equation did not converge");
    const double sinDE = std::sin(dE);
    const double oneMinusCos = 1.0 - std::cos(dE);
    const double r = a + (r0 - a) * std::cos(dE) + sigma0 * sqrtA * sinDE;
    const double f = 1.0 - a / r0 * oneMinusCos;
    const double g = remainder / meanMotion - (dE - sinDE) / meanMotion;
    const double fDot = -std::sqrt(mu * a) * sinDE / (r * r0);
    const double gDot = 1.0 - a / r * oneMinusCos;
    return {f * r0v + g * v0v, fDot * r0v + gDot * v0v};
}

double specificOrbitalEnergy(const OrbitState& state, double mu) {
    return 0.5 * state.velocity.squaredNorm() - mu / state.position.norm();
}

}  // namespace leme::models
