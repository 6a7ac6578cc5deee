#pragma once
// The integrator pattern of thesis Appendix B: an integration method (ISolver) is kept apart from
// the equations it integrates (a derivative callback over a state vector), so a model can swap
// RK4 for CVODE by a parameter without touching its equations.

#include <Eigen/Core>
#include <functional>

namespace leme::models {

// dx/dt = f(t, x), written into dxdt (sized like x). Must not throw: CVODE calls it from C.
using DerivativeFunction = std::function<void(double t, Eigen::Ref<const Eigen::VectorXd> x,
                                              Eigen::Ref<Eigen::VectorXd> dxdt)>;

class ISolver {
  public:
    virtual ~ISolver() = default;
    // Advances x from t0 to t1 (s, t1 >= t0). Each call starts afresh from x: the models hold
    // their inputs constant over a step, so a solver must not carry history across that jump.
    virtual void integrate(double t0, double t1, Eigen::VectorXd& x) = 0;
};

}  // namespace leme::models
