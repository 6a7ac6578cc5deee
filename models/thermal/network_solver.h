#pragma once
// The heat balance of a thermal network, C_i dT_i/dt = Σ G (T_j − T_i) + Σ σεAF (T_j⁴ − T_i⁴) +
// P_i, integrated by SUNDIALS CVODE (BDF, Newton) with an analytic Jacobian and a banded (chains),
// sparse KLU (general networks) or dense linear solver.
//
// Each node that exchanges heat with a boundary node carries one more state per kind of
// exchange: the energy it has sent there since the interval began (radiated, conducted). The
// heat balance Σ C_i T_i + radiated + conducted − ∫ΣP is then a linear invariant of the system,
// which BDF with Newton iterations on the exact Jacobian keeps to round-off: the energy the
// model reports as radiated is what left the nodes, step by step.
//
// CVODE is re-initialised for every interval (the loads jump between them), and the KLU
// factorisation redone with it, so an interval's result depends only on its start: a restored
// snapshot continues bit-identically and nothing of the solver goes into it.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace leme::models::thermal {

enum class LinearSolverKind : std::int32_t { Auto = 0, Band = 1, Sparse = 2, Dense = 3 };

// The equations, in diffusion-node indices 0..n-1. The structure (which pairs exchange heat,
// which nodes reach a boundary) is fixed when the solver is made; the values may change before
// every interval (emissivity, boundary temperatures, loads).
struct NetworkEquations {
    struct Edge {  // between two diffusion nodes, every conductor between them summed
        std::size_t i = 0;
        std::size_t j = 0;
        double g = 0.0;  // W/K
        double k = 0.0;  // σ·ε·A·F, W/K^4
    };
    std::size_t n = 0;
    std::vector<double> capacitance;  // J/K
    std::vector<Edge> edges;
    // Per node, to the boundaries: Σ G, Σ G·Tb (linear); Σ k, Σ k·Tb⁴ (radiation).
    std::vector<double> sinkG, sinkGT, sinkK, sinkKT4;
    std::vector<bool> hasLinearSink, hasRadiationSink;  // structure: a conductor exists
    std::vector<double> power;                          // W, held over the interval

    void resize(std::size_t nodes);
};

struct SolverStatistics {
    std::int64_t steps = 0;
    std::int64_t rightHandSides = 0;
    std::int64_t jacobians = 0;
    std::int64_t linearSetups = 0;
    std::int64_t errorTestFailures = 0;
    std::int64_t nonlinearFailures = 0;
};

struct IntervalResult {
    double radiated = 0.0;   // J sent to boundary nodes by radiation over the interval
    double conducted = 0.0;  // J sent to boundary nodes by linear conductors
    SolverStatistics statistics;
};

class NetworkSolver {
  public:
    // `structure` gives n, the edges and the sink flags; `kind` Auto picks Band for a narrow
    // band, else Sparse.
    NetworkSolver(const NetworkEquations& structure, LinearSolverKind kind,
                  double relativeTolerance, double absoluteTolerance);
    ~NetworkSolver();
    NetworkSolver(const NetworkSolver&) = delete;
    NetworkSolver& operator=(const NetworkSolver&) = delete;

    // Advances `temperature` (n values, K) over `seconds` under `equations` (same structure).
    // Throws with CVODE's message when it fails.
    IntervalResult integrate(const NetworkEquations& equations, double seconds,
                             std::span<double> temperature);

    LinearSolverKind kind() const { return kind_; }  // never Auto
    std::size_t stateSize() const { return size_; }
    std::size_t upperBandwidth() const { return upper_; }
    std::size_t lowerBandwidth() const { return lower_; }

    // CVODE's callbacks (C linkage wrappers forward here).
    int rightHandSide(const double* y, double* ydot);
    int jacobian(const double* y, void* matrix);
    void cvodeError(const char* module, const char* function, const char* message);

  private:
    struct Sundials;

    void buildPattern(const NetworkEquations& structure);

    LinearSolverKind kind_;
    double relativeTolerance_;
    double absoluteTolerance_;
    std::size_t n_ = 0;
    std::size_t size_ = 0;               // states: n temperatures and the energy accumulators
    std::vector<std::size_t> position_;  // node -> state index of its temperature
    std::vector<std::ptrdiff_t> radiatedState_, conductedState_;  // node -> state, or -1
    std::vector<double> flow_;  // scratch: net heat into each node
    std::vector<double> cube_;  // scratch: T³ of each node
    // The Jacobian's pattern in compressed-column order, and where each term goes in it.
    std::vector<std::int64_t> columnStart_, rowIndex_;
    std::vector<double> values_;
    std::vector<std::size_t> diagonalAt_, radiatedAt_, conductedAt_;
    std::vector<std::size_t> edgeIJAt_, edgeJIAt_;  // (i row, j column), (j row, i column)
    std::size_t upper_ = 0;
    std::size_t lower_ = 0;
    const NetworkEquations* equations_ = nullptr;  // during integrate()
    std::string lastError_;
    std::unique_ptr<Sundials> sundials_;
};

const char* linearSolverName(LinearSolverKind kind);

}  // namespace leme::models::thermal
