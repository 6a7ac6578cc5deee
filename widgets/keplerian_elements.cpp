#include "keplerian_elements.h"

#include <cmath>
#include <numbers>

namespace leme::widgets {

std::array<double, 6> KeplerianElements::toArray() const {
    return {semiMajorAxis,     eccentricity, inclination, rightAscensionOfAscendingNode,
            argumentOfPerigee, meanAnomaly};
}

KeplerianElements KeplerianElements::fromArray(const std::array<double, 6>& values) {
    return {values[0], values[1], values[2], values[3], values[4], values[5]};
}

double wrapTwoPi(double angle) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    double wrapped = std::fmod(angle, kTwoPi);
    if (wrapped < 0.0) wrapped += kTwoPi;
    return wrapped >= kTwoPi ? 0.0 : wrapped;
}

double trueAnomalyFromMean(double meanAnomaly, double eccentricity) {
    const double m = wrapTwoPi(meanAnomaly);
    double eccentric = eccentricity < 0.8 ? m : std::numbers::pi;  // a start Newton cannot miss
    for (int iteration = 0; iteration < 50; ++iteration) {
        const double step = (eccentric - eccentricity * std::sin(eccentric) - m) /
                            (1.0 - eccentricity * std::cos(eccentric));
        eccentric -= step;
        if (std::abs(step) < 1e-14) break;
    }
    return 2.0 * std::atan2(std::sqrt(1.0 + eccentricity) * std::sin(eccentric / 2.0),
                            std::sqrt(1.0 - eccentricity) * std::cos(eccentric / 2.0));
}

double orbitRadius(const KeplerianElements& elements, double trueAnomaly) {
    const double e = elements.eccentricity;
    return elements.semiMajorAxis * (1.0 - e * e) / (1.0 + e * std::cos(trueAnomaly));
}

}  // namespace leme::widgets
