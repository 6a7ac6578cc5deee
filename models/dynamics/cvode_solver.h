#pragma once
// SUNDIALS CVODE (variable order, variable step) behind the ISolver interface. Adams-Moulton with
// fixed-point iteration suits the non-stiff attitude equations; BDF with Newton iteration and a
// dense linear solver (finite-difference Jacobian) is there for stiff ones.
//
// CVODE is re-initialised at every integrate() call: a model's inputs (torques) jump between
// steps, and a multistep method must not carry its history across a discontinuity. The price is
// a low-order start each step; the gain is that the solver keeps no memory between steps, so a
// snapshot needs nothing from it and a restored run continues bit-identically.

#include <cstddef>
#include <memory>

#include "models/dynamics/i_solver.h"

namespace leme::models {

enum class CvodeMethod { Adams, Bdf };

struct CvodeSettings {
    CvodeMethod method = CvodeMethod::Adams;
    double relativeTolerance = 1e-12;
    double absoluteTolerance = 1e-14;
    double maxStep = 0.0;               // s; 0 lets CVODE choose
    long maxInternalSteps = 1'000'000;  // per integrate() call, before CVODE gives up
};

class CvodeSolver final : public ISolver {
  public:
    CvodeSolver(DerivativeFunction derivative, std::size_t size, CvodeSettings settings);
    ~CvodeSolver() override;
    CvodeSolver(const CvodeSolver&) = delete;
    CvodeSolver& operator=(const CvodeSolver&) = delete;

    void integrate(double t0, double t1, Eigen::VectorXd& x) override;

    // CVODE's right-hand side callback; y and ydot are N_Vectors, self is this solver.
    static int rightHandSide(double t, void* y, void* ydot, void* self);

  private:
    struct Sundials;  // the C handles, kept out of this header so SUNDIALS links privately

    DerivativeFunction derivative_;
    std::size_t size_;
    CvodeSettings settings_;
    std::unique_ptr<Sundials> sundials_;
};

}  // namespace leme::models
