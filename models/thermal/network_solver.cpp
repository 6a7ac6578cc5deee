#include "models/thermal/network_solver.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace leme::models::thermal {

void NetworkEquations::resize(std::size_t nodes) {
    n = nodes;
    capacitance.assign(n, 0.0);
    sinkG.assign(n, 0.0);
    sinkGT.assign(n, 0.0);
    sinkK.assign(n, 0.0);
    sinkKT4.assign(n, 0.0);
    hasLinearSink.assign(n, false);
    hasRadiationSink.assign(n, false);
    power.assign(n, 0.0);
}

const char* linearSolverName(LinearSolverKind kind) {
    switch (kind) {
        case LinearSolverKind::Auto:
            return "Auto";
        case LinearSolverKind::Band:
            return "Band";
        case LinearSolverKind::Sparse:
            return "Sparse";
        case LinearSolverKind::Dense:
            return "Dense";
    }
    return "?";
}

struct NetworkSolver::Sundials {
    SUNContext context = nullptr;
    N_Vector state = nullptr;
    N_Vector absoluteTolerances = nullptr;
    void* cvode = nullptr;
    SUNMatrix matrix = nullptr;
    SUNLinearSolver linear = nullptr;
    bool started = false;  // CVodeInit done; later intervals use CVodeReInit

    ~Sundials() {
        if (cvode != nullptr) CVodeFree(&cvode);
        if (linear != nullptr) SUNLinSolFree(linear);
        if (matrix != nullptr) SUNMatDestroy(matrix);
        if (absoluteTolerances != nullptr) N_VDestroy(absoluteTolerances);
        if (state != nullptr) N_VDestroy(state);
        if (context != nullptr) SUNContext_Free(&context);
    }
};

namespace {

// A band this narrow (a chain, with its energy states interleaved) is solved as a band.
constexpr std::size_t kWidestBand = 8;

template <typename T>
T* require(T* handle, const char* what) {
    if (handle == nullptr) throw std::runtime_error(std::string("CVODE: cannot create ") + what);
    return handle;
}

int cvodeRightHandSide(sunrealtype, N_Vector y, N_Vector ydot, void* self) {
    return static_cast<NetworkSolver*>(self)->rightHandSide(N_VGetArrayPointer(y),
                                                            N_VGetArrayPointer(ydot));
}

int cvodeJacobian(sunrealtype, N_Vector y, N_Vector, SUNMatrix jacobian, void* self, N_Vector,
                  N_Vector, N_Vector) {
    return static_cast<NetworkSolver*>(self)->jacobian(N_VGetArrayPointer(y), jacobian);
}

void cvodeErrorHandler(int, const char* module, const char* function, char* message, void* self) {
    static_cast<NetworkSolver*>(self)->cvodeError(module, function, message);
}

}  // namespace

NetworkSolver::NetworkSolver(const NetworkEquations& structure, LinearSolverKind kind,
                             double relativeTolerance, double absoluteTolerance)
    : kind_(kind),
      relativeTolerance_(relativeTolerance),
      absoluteTolerance_(absoluteTolerance),
      sundials_(std::make_unique<Sundials>()) {
    if (!(relativeTolerance > 0.0) || !(absoluteTolerance > 0.0))
        throw std::invalid_argument("thermal network: tolerances must be positive");
    buildPattern(structure);
    if (kind_ == LinearSolverKind::Auto) {
        kind_ = std::max(upper_, lower_) <= kWidestBand ? LinearSolverKind::Band
                                                        : LinearSolverKind::Sparse;
    }
    Sundials& s = *sundials_;
    if (SUNContext_Create(nullptr, &s.context) != 0) throw std::runtime_error("CVODE: no context");
    const auto length = static_cast<sunindextype>(size_);
    s.state = require(N_VNew_Serial(length, s.context), "state vector");
    s.absoluteTolerances = require(N_VNew_Serial(length, s.context), "tolerance vector");
    // A node's energy states are weighed as its temperature is: C·atol joules for atol kelvin.
    sunrealtype* atol = N_VGetArrayPointer(s.absoluteTolerances);
    for (std::size_t i = 0; i < n_; ++i) {
        atol[position_[i]] = absoluteTolerance_;
        const double joules = absoluteTolerance_ * structure.capacitance[i];
        if (radiatedState_[i] >= 0) atol[radiatedState_[i]] = joules;
        if (conductedState_[i] >= 0) atol[conductedState_[i]] = joules;
    }
    s.cvode = require(CVodeCreate(CV_BDF, s.context), "integrator");
    switch (kind_) {
        case LinearSolverKind::Band:
            s.matrix = require(SUNBandMatrix(length, static_cast<sunindextype>(upper_),
                                             static_cast<sunindextype>(lower_), s.context),
                               "band matrix");
            s.linear = require(SUNLinSol_Band(s.state, s.matrix, s.context), "band solver");
            break;
        case LinearSolverKind::Sparse:
            s.matrix =
                require(SUNSparseMatrix(length, length, static_cast<sunindextype>(rowIndex_.size()),
                                        CSC_MAT, s.context),
                        "sparse matrix");
            s.linear = require(SUNLinSol_KLU(s.state, s.matrix, s.context), "KLU solver");
            break;
        case LinearSolverKind::Dense:
        case LinearSolverKind::Auto:
            s.matrix = require(SUNDenseMatrix(length, length, s.context), "dense matrix");
            s.linear = require(SUNLinSol_Dense(s.state, s.matrix, s.context), "dense solver");
            break;
    }
}

NetworkSolver::~NetworkSolver() = default;

void NetworkSolver::buildPattern(const NetworkEquations& structure) {
    n_ = structure.n;
    position_.assign(n_, 0);
    radiatedState_.assign(n_, -1);
    conductedState_.assign(n_, -1);
    // Each node's energy states right after its temperature keep a chain's band narrow.
    std::size_t next = 0;
    for (std::size_t i = 0; i < n_; ++i) {
        position_[i] = next++;
        if (structure.hasRadiationSink[i]) radiatedState_[i] = static_cast<std::ptrdiff_t>(next++);
        if (structure.hasLinearSink[i]) conductedState_[i] = static_cast<std::ptrdiff_t>(next++);
    }
    size_ = next;
    flow_.assign(n_, 0.0);
    cube_.assign(n_, 0.0);

    // (column, row) of every entry; the diagonal always (CVODE adds the identity in place).
    std::vector<std::pair<std::size_t, std::size_t>> entries;
    for (std::size_t r = 0; r < size_; ++r) entries.emplace_back(r, r);
    for (std::size_t i = 0; i < n_; ++i) {
        if (radiatedState_[i] >= 0)
            entries.emplace_back(position_[i], static_cast<std::size_t>(radiatedState_[i]));
        if (conductedState_[i] >= 0)
            entries.emplace_back(position_[i], static_cast<std::size_t>(conductedState_[i]));
    }
    for (const auto& e : structure.edges) {
        entries.emplace_back(position_[e.j], position_[e.i]);
        entries.emplace_back(position_[e.i], position_[e.j]);
    }
    std::sort(entries.begin(), entries.end());
    entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
    columnStart_.assign(size_ + 1, 0);
    rowIndex_.clear();
    for (const auto& [column, row] : entries) {
        ++columnStart_[column + 1];
        rowIndex_.push_back(static_cast<std::int64_t>(row));
        upper_ = std::max(upper_, column > row ? column - row : 0);
        lower_ = std::max(lower_, row > column ? row - column : 0);
    }
    for (std::size_t c = 0; c < size_; ++c) columnStart_[c + 1] += columnStart_[c];
    values_.assign(entries.size(), 0.0);
    auto at = [&](std::size_t row, std::size_t column) {
        const auto it = std::lower_bound(entries.begin(), entries.end(), std::pair{column, row});
        return static_cast<std::size_t>(it - entries.begin());
    };
    diagonalAt_.assign(n_, 0);
    radiatedAt_.assign(n_, 0);
    conductedAt_.assign(n_, 0);
    for (std::size_t i = 0; i < n_; ++i) {
        diagonalAt_[i] = at(position_[i], position_[i]);
        if (radiatedState_[i] >= 0)
            radiatedAt_[i] = at(static_cast<std::size_t>(radiatedState_[i]), position_[i]);
        if (conductedState_[i] >= 0)
            conductedAt_[i] = at(static_cast<std::size_t>(conductedState_[i]), position_[i]);
    }
    edgeIJAt_.clear();
    edgeJIAt_.clear();
    for (const auto& e : structure.edges) {
        edgeIJAt_.push_back(at(position_[e.i], position_[e.j]));
        edgeJIAt_.push_back(at(position_[e.j], position_[e.i]));
    }
}

int NetworkSolver::rightHandSide(const double* y, double* ydot) {
    const NetworkEquations& eq = *equations_;
    for (std::size_t i = 0; i < n_; ++i) {
        const double t = y[position_[i]];
        if (!std::isfinite(t)) return 1;  // recoverable: CVODE retries with a smaller step
        const double t3 = t * t * t;
        cube_[i] = t3;
        const double radiated = eq.sinkK[i] * t3 * t - eq.sinkKT4[i];
        const double conducted = eq.sinkG[i] * t - eq.sinkGT[i];
        flow_[i] = eq.power[i] - radiated - conducted;
        if (radiatedState_[i] >= 0) ydot[radiatedState_[i]] = radiated;
        if (conductedState_[i] >= 0) ydot[conductedState_[i]] = conducted;
    }
    for (const auto& e : eq.edges) {
        const double ti = y[position_[e.i]];
        const double tj = y[position_[e.j]];
        const double q = e.g * (tj - ti) + e.k * (cube_[e.j] * tj - cube_[e.i] * ti);
        flow_[e.i] += q;
        flow_[e.j] -= q;
    }
    for (std::size_t i = 0; i < n_; ++i) ydot[position_[i]] = flow_[i] / eq.capacitance[i];
    return 0;
}

int NetworkSolver::jacobian(const double* y, void* matrix) {
    const NetworkEquations& eq = *equations_;
    std::fill(values_.begin(), values_.end(), 0.0);
    for (std::size_t i = 0; i < n_; ++i) {
        const double t = y[position_[i]];
        const double t3 = t * t * t;
        cube_[i] = t3;
        const double radiated = 4.0 * eq.sinkK[i] * t3;
        values_[diagonalAt_[i]] -= (eq.sinkG[i] + radiated) / eq.capacitance[i];
        if (radiatedState_[i] >= 0) values_[radiatedAt_[i]] = radiated;
        if (conductedState_[i] >= 0) values_[conductedAt_[i]] = eq.sinkG[i];
    }
    for (std::size_t e = 0; e < eq.edges.size(); ++e) {
        const auto& edge = eq.edges[e];
        const double fromJ = edge.g + 4.0 * edge.k * cube_[edge.j];  // d flow(i->j side) / dTj
        const double fromI = edge.g + 4.0 * edge.k * cube_[edge.i];
        values_[edgeIJAt_[e]] += fromJ / eq.capacitance[edge.i];
        values_[diagonalAt_[edge.i]] -= fromI / eq.capacitance[edge.i];
        values_[edgeJIAt_[e]] += fromI / eq.capacitance[edge.j];
        values_[diagonalAt_[edge.j]] -= fromJ / eq.capacitance[edge.j];
    }
    auto* J = static_cast<SUNMatrix>(matrix);
    switch (kind_) {
        case LinearSolverKind::Sparse: {
            sunindextype* starts = SUNSparseMatrix_IndexPointers(J);
            sunindextype* rows = SUNSparseMatrix_IndexValues(J);
            sunrealtype* data = SUNSparseMatrix_Data(J);
            for (std::size_t c = 0; c <= size_; ++c)
                starts[c] = static_cast<sunindextype>(columnStart_[c]);
            for (std::size_t k = 0; k < rowIndex_.size(); ++k) {
                rows[k] = static_cast<sunindextype>(rowIndex_[k]);
                data[k] = values_[k];
            }
            break;
        }
        case LinearSolverKind::Band:
            for (std::size_t c = 0; c < size_; ++c) {
                sunrealtype* column = SUNBandMatrix_Column(J, static_cast<sunindextype>(c));
                for (auto k = columnStart_[c]; k < columnStart_[c + 1]; ++k) {
                    const auto row = static_cast<std::ptrdiff_t>(rowIndex_[k]);
                    column[row - static_cast<std::ptrdiff_t>(c)] = values_[k];
                }
            }
            break;
        case LinearSolverKind::Dense:
        case LinearSolverKind::Auto:
            for (std::size_t c = 0; c < size_; ++c) {
                sunrealtype* column = SUNDenseMatrix_Column(J, static_cast<sunindextype>(c));
                for (auto k = columnStart_[c]; k < columnStart_[c + 1]; ++k)
                    column[rowIndex_[k]] = values_[k];
            }
            break;
    }
    return 0;
}

void NetworkSolver::cvodeError(const char* module, const char* function, const char* message) {
    lastError_ = std::string(module ? module : "CVODE") + " " + (function ? function : "") + ": " +
                 (message ? message : "");
}

IntervalResult NetworkSolver::integrate(const NetworkEquations& equations, double seconds,
                                        std::span<double> temperature) {
    IntervalResult result;
    if (!(seconds > 0.0)) return result;
    if (equations.n != n_ || temperature.size() != n_)
        throw std::invalid_argument("thermal network: the network changed size");
    Sundials& s = *sundials_;
    equations_ = &equations;
    sunrealtype* y = N_VGetArrayPointer(s.state);
    for (std::size_t i = 0; i < n_; ++i) {
        y[position_[i]] = temperature[i];
        if (radiatedState_[i] >= 0) y[radiatedState_[i]] = 0.0;
        if (conductedState_[i] >= 0) y[conductedState_[i]] = 0.0;
    }
    auto check = [&](int flag, const char* call) {
        if (flag >= 0) return;
        char* name = CVodeGetReturnFlagName(flag);
        std::string text = std::string("CVODE: ") + call + " failed: " + (name ? name : "?");
        std::free(name);
        if (!lastError_.empty()) text += " (" + lastError_ + ")";
        lastError_.clear();
        throw std::runtime_error(text);
    };
    // The interval starts at 0: the equations do not depend on time, and an interval computed
    // after a restore starts from the same numbers as the one it replaces.
    if (!s.started) {
        check(CVodeInit(s.cvode, cvodeRightHandSide, 0.0, s.state), "CVodeInit");
        check(CVodeSetUserData(s.cvode, this), "CVodeSetUserData");
        check(CVodeSetErrHandlerFn(s.cvode, cvodeErrorHandler, this), "CVodeSetErrHandlerFn");
        check(CVodeSVtolerances(s.cvode, relativeTolerance_, s.absoluteTolerances),
              "CVodeSVtolerances");
        check(CVodeSetLinearSolver(s.cvode, s.linear, s.matrix), "CVodeSetLinearSolver");
        check(CVodeSetJacFn(s.cvode, cvodeJacobian), "CVodeSetJacFn");
        check(CVodeSetMaxNumSteps(s.cvode, 1'000'000), "CVodeSetMaxNumSteps");
        s.started = true;
    } else {
        check(CVodeReInit(s.cvode, 0.0, s.state), "CVodeReInit");
        if (kind_ == LinearSolverKind::Sparse) {
            // A fresh factorisation (pivots included), not a refactorisation of the last one.
            check(
                SUNLinSol_KLUReInit(s.linear, s.matrix, static_cast<sunindextype>(rowIndex_.size()),
                                    SUNKLU_REINIT_PARTIAL),
                "SUNLinSol_KLUReInit");
        }
    }
    check(CVodeSetStopTime(s.cvode, seconds), "CVodeSetStopTime");
    sunrealtype reached = 0.0;
    while (reached < seconds) check(CVode(s.cvode, seconds, s.state, &reached, CV_NORMAL), "CVode");
    equations_ = nullptr;

    for (std::size_t i = 0; i < n_; ++i) {
        temperature[i] = y[position_[i]];
        if (radiatedState_[i] >= 0) result.radiated += y[radiatedState_[i]];
        if (conductedState_[i] >= 0) result.conducted += y[conductedState_[i]];
    }
    long value = 0;
    SolverStatistics& st = result.statistics;
    CVodeGetNumSteps(s.cvode, &value);
    st.steps = value;
    CVodeGetNumRhsEvals(s.cvode, &value);
    st.rightHandSides = value;
    CVodeGetNumJacEvals(s.cvode, &value);
    st.jacobians = value;
    CVodeGetNumLinSolvSetups(s.cvode, &value);
    st.linearSetups = value;
    CVodeGetNumErrTestFails(s.cvode, &value);
    st.errorTestFailures = value;
    CVodeGetNumNonlinSolvConvFails(s.cvode, &value);
    st.nonlinearFailures = value;
    return result;
}

}  // namespace leme::models::thermal
