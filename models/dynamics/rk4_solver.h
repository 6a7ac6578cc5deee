#pragma once
// Classical fourth-order Runge-Kutta with a fixed step: the interval of each integrate() call is
// cut into the fewest equal sub-steps no longer than maxStep.

#include "models/dynamics/i_solver.h"

namespace leme::models {

class Rk4Solver final : public ISolver {
  public:
    Rk4Solver(DerivativeFunction derivative, double maxStep);
    void integrate(double t0, double t1, Eigen::VectorXd& x) override;

  private:
    DerivativeFunction derivative_;
    double maxStep_;  // s
    Eigen::VectorXd k1_, k2_, k3_, k4_, probe_;
};

}  // namespace leme::models
