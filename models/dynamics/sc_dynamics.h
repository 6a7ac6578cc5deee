#pragma once
// Spacecraft dynamics (thesis 6.1.1): rigid-body attitude and a two-body orbit.
//
// Attitude: Euler's equations with the full inertia tensor,
//   I dw/dt = T - w x (I w + h_wheels),
// and quaternion kinematics dq/dt = q (x) (0, w) / 2, with q the body frame relative to J2000
// (v_J = q v_B). Integrated by an ISolver (RK4 or CVODE, parameter SCDyn_P_Solver) with
// sub-steps of at most SCDyn_P_Step; the torques are held over each Step.
//
// Orbit: exact Kepler propagation of the current position and velocity (Lagrange f and g), so
// the orbit needs no integrator, conserves energy to round-off, and a set on the position or
// velocity changes the orbit directly. The six elements are parameters; the entry point
// UpdateStateVector (run by Initialise, and by steering after an element changes) recomputes
// the position and velocity from them.
//
// Time: Step brings the state from the time it last ran to the current simulation time.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>

#include "kernel/model.h"
#include "kernel/sim_time.h"
#include "models/dynamics/i_solver.h"

namespace leme::models {

class SCDynamics : public Model {
  public:
    explicit SCDynamics(std::string name);
    ~SCDynamics() override;

    void publish(Publisher& publisher) override;
    void initialise() override;
    // Only the last-run time: the solvers restart at each Step and keep no memory.
    void store(StateWriter& writer) const override { writer.write(lastTime_); }
    void restore(StateReader& reader) override { reader.read(lastTime_); }

    void step();               // entry point "Step"
    void updateStateVector();  // entry point "UpdateStateVector"

    enum SolverKind : std::int32_t { Rk4 = 0, Cvode = 1 };

  private:
    struct SolverChoice {
        std::int32_t kind = -1;
        std::int32_t cvodeMethod = -1;
        double step = 0.0;
        double relativeTolerance = 0.0;
        double absoluteTolerance = 0.0;
        bool operator==(const SolverChoice&) const = default;
    };

    void attitudeDerivative(Eigen::Ref<const Eigen::VectorXd> x,
                            Eigen::Ref<Eigen::VectorXd> dxdt) const;
    ISolver& solver();   // the solver the parameters ask for, rebuilt when they change
    void loadInertia();  // validates SCDyn_P_Inertia into inertia_ and its inverse
    void updateDerivedOutputs();

    // Orbit parameters (a 700 km sun-synchronous-like LEO by default).
    double semiMajorAxis_ = 7'078'137.0;  // m
    double eccentricity_ = 0.001;
    double inclination_ = 1.7137;  // rad (98.19 deg)
    double raan_ = 0.0;            // rad
    double argPerigee_ = 0.0;      // rad
    double meanAnomaly_ = 0.0;     // rad, at epoch
    // Body parameters.
    std::array<double, 9> inertiaValues_{20.0, 0.0, 0.0, 0.0, 25.0, 0.0, 0.0, 0.0, 15.0};  // kg m^2
    // Integrator parameters.
    std::int32_t solverKind_ = Rk4;
    std::int32_t cvodeMethod_ = 0;  // 0 Adams, 1 BDF
    double step_ = 0.1;             // s
    double relativeTolerance_ = 1e-12;
    double absoluteTolerance_ = 1e-14;

    // Inputs.
    Eigen::Vector3d torque_{0.0, 0.0, 0.0};              // N m, body
    Eigen::Vector3d perturbationTorque_{0.0, 0.0, 0.0};  // N m, body
    Eigen::Vector3d wheelMomentum_{0.0, 0.0, 0.0};       // N m s, body

    // State outputs.
    Eigen::Quaterniond attitude_{Eigen::Quaterniond::Identity()};  // body relative to J2000
    Eigen::Vector3d rate_{0.0, 0.0, 0.0};                          // rad/s, body
    Eigen::Vector3d position_{0.0, 0.0, 0.0};                      // m, J2000
    Eigen::Vector3d velocity_{0.0, 0.0, 0.0};                      // m/s, J2000

    // Derived outputs.
    Eigen::Vector3d angularMomentum_{0.0, 0.0, 0.0};  // N m s, J2000, body plus wheels
    double rotationalEnergy_ = 0.0;                   // J
    double orbitalEnergy_ = 0.0;                      // J/kg

    // Private state.
    Nanoseconds lastTime_ = 0;
    Eigen::Matrix3d inertia_ = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d inverseInertia_ = Eigen::Matrix3d::Identity();
    Eigen::Vector3d appliedTorque_{0.0, 0.0, 0.0};  // held over the current Step
    Eigen::VectorXd attitudeState_;                 // q x, y, z, w, then w
    std::unique_ptr<ISolver> solver_;
    SolverChoice solverChoice_;
};

}  // namespace leme::models
