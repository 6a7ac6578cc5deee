#include "models/dynamics/rk4_solver.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace leme::models {

Rk4Solver::Rk4Solver(DerivativeFunction derivative, double maxStep)
    : derivative_(std::move(derivative)), maxStep_(maxStep) {
    if (!(maxStep_ > 0.0)) throw std::invalid_argument("RK4: the step must be positive");
}

void Rk4Solver::integrate(double t0, double t1, Eigen::VectorXd& x) {
    const double span = t1 - t0;
    if (span <= 0.0) return;
    const auto steps = static_cast<long>(std::ceil(span / maxStep_));
    const double h = span / static_cast<double>(steps);
    const Eigen::Index n = x.size();
    k1_.resize(n);
    k2_.resize(n);
    k3_.resize(n);
    k4_.resize(n);
    probe_.resize(n);
    for (long i = 0; i < steps; ++i) {
        // t from the start each time, so the sub-step times do not accumulate round-off.
        const double t = t0 + static_cast<double>(i) * h;
        derivative_(t, x, k1_);
        probe_ = x + 0.5 * h * k1_;
        derivative_(t + 0.5 * h, probe_, k2_);
        probe_ = x + 0.5 * h * k2_;
        derivative_(t + 0.5 * h, probe_, k3_);
        probe_ = x + h * k3_;
        derivative_(t + h, probe_, k4_);
        x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    }
}

}  // namespace leme::models
