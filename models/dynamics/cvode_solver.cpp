#include "models/dynamics/cvode_solver.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

namespace leme::models {

struct CvodeSolver::Sundials {
    SUNContext context = nullptr;
    N_Vector state = nullptr;
    void* cvode = nullptr;
    SUNNonlinearSolver fixedPoint = nullptr;
    SUNMatrix jacobian = nullptr;
    SUNLinearSolver dense = nullptr;
    bool started = false;  // CVodeInit done; later calls use CVodeReInit

    ~Sundials() {
        if (cvode != nullptr) CVodeFree(&cvode);
        if (fixedPoint != nullptr) SUNNonlinSolFree(fixedPoint);
        if (dense != nullptr) SUNLinSolFree(dense);
        if (jacobian != nullptr) SUNMatDestroy(jacobian);
        if (state != nullptr) N_VDestroy(state);
        if (context != nullptr) SUNContext_Free(&context);
    }
};

namespace {

void check(int flag, const char* call) {
    if (flag >= 0) return;
    char* name = CVodeGetReturnFlagName(flag);
    const std::string text = std::string("CVODE: ") + call + " failed: " + (name ? name : "?");
    std::free(name);
    throw std::runtime_error(text);
}

template <typename T>
T* require(T* handle, const char* what) {
    if (handle == nullptr) throw std::runtime_error(std::string("CVODE: cannot create ") + what);
    return handle;
}

// CVODE's callback signature, forwarding to the solver object.
int cvodeRightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
    return CvodeSolver::rightHandSide(t, y, ydot, self);
}

}  // namespace

CvodeSolver::CvodeSolver(DerivativeFunction derivative, std::size_t size, CvodeSettings settings)
    : derivative_(std::move(derivative)),
      size_(size),
      settings_(settings),
      sundials_(std::make_unique<Sundials>()) {
    if (!(settings_.relativeTolerance > 0.0) || !(settings_.absoluteTolerance > 0.0))
        throw std::invalid_argument("CVODE: tolerances must be positive");
    Sundials& s = *sundials_;
    if (SUNContext_Create(nullptr, &s.context) != 0) throw std::runtime_error("CVODE: no context");
    const auto length = static_cast<sunindextype>(size_);
    s.state = require(N_VNew_Serial(length, s.context), "state vector");
    const int method = settings_.method == CvodeMethod::Adams ? CV_ADAMS : CV_BDF;
    s.cvode = require(CVodeCreate(method, s.context), "integrator");
}

CvodeSolver::~CvodeSolver() = default;

int CvodeSolver::rightHandSide(double t, void* y, void* ydot, void* self) {
    auto& solver = *static_cast<CvodeSolver*>(self);
    const auto n = static_cast<Eigen::Index>(solver.size_);
    const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(static_cast<N_Vector>(y)), n);
    Eigen::Map<Eigen::VectorXd> dxdt(N_VGetArrayPointer(static_cast<N_Vector>(ydot)), n);
    solver.derivative_(t, x, dxdt);
    return 0;
}

void CvodeSolver::integrate(double t0, double t1, Eigen::VectorXd& x) {
    if (t1 <= t0) return;
    if (static_cast<std::size_t>(x.size()) != size_)
        throw std::invalid_argument("CVODE: state vector size changed");
    Sundials& s = *sundials_;
    sunrealtype* y = N_VGetArrayPointer(s.state);
    for (Eigen::Index i = 0; i < x.size(); ++i) y[i] = x[i];

    if (!s.started) {
        check(CVodeInit(s.cvode, cvodeRightHandSide, t0, s.state), "CVodeInit");
        check(CVodeSetUserData(s.cvode, this), "CVodeSetUserData");
        check(CVodeSStolerances(s.cvode, settings_.relativeTolerance, settings_.absoluteTolerance),
              "CVodeSStolerances");
        if (settings_.method == CvodeMethod::Adams) {
            s.fixedPoint =
                require(SUNNonlinSol_FixedPoint(s.state, 0, s.context), "fixed-point solver");
            check(CVodeSetNonlinearSolver(s.cvode, s.fixedPoint), "CVodeSetNonlinearSolver");
        } else {
            const auto n = static_cast<sunindextype>(size_);
            s.jacobian = require(SUNDenseMatrix(n, n, s.context), "dense matrix");
            s.dense = require(SUNLinSol_Dense(s.state, s.jacobian, s.context), "dense solver");
            check(CVodeSetLinearSolver(s.cvode, s.dense, s.jacobian), "CVodeSetLinearSolver");
        }
        check(CVodeSetMaxNumSteps(s.cvode, settings_.maxInternalSteps), "CVodeSetMaxNumSteps");
        if (settings_.maxStep > 0.0)
            check(CVodeSetMaxStep(s.cvode, settings_.maxStep), "CVodeSetMaxStep");
        s.started = true;
    } else {
        check(CVodeReInit(s.cvode, t0, s.state), "CVodeReInit");
    }
    // Never step past t1: the equations' inputs are only valid up to there.
    check(CVodeSetStopTime(s.cvode, t1), "CVodeSetStopTime");
    sunrealtype reached = t0;
    while (reached < t1) check(CVode(s.cvode, t1, s.state, &reached, CV_NORMAL), "CVode");
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = y[i];
}

}  // namespace leme::models
