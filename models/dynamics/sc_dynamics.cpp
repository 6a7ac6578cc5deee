#include "models/dynamics/sc_dynamics.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "kernel/time_keeper.h"
#include "models/dynamics/cvode_solver.h"
#include "models/dynamics/kepler_orbit.h"
#include "models/dynamics/rk4_solver.h"

namespace leme::models {

namespace {
constexpr Eigen::Index kAttitudeStateSize = 7;  // quaternion (4) and body rate (3)
}

SCDynamics::SCDynamics(std::string name)
    : Model(std::move(name)), attitudeState_(kAttitudeStateSize) {}

SCDynamics::~SCDynamics() = default;

void SCDynamics::publish(Publisher& p) {
    const auto parameter = [](std::string unit, std::string description, double min, double max) {
        return FieldMeta{.unit = std::move(unit),
                         .description = std::move(description),
                         .kind = FieldKind::Parameter,
                         .min = min,
                         .max = max};
    };
    constexpr double kInf = std::numeric_limits<double>::infinity();
    p.field("SCDyn_P_SemiMajorAxis", semiMajorAxis_,
            parameter("m", "semi-major axis (run UpdateStateVector to apply)", 1.0, kInf));
    p.field("SCDyn_P_Eccentricity", eccentricity_,
            parameter("", "eccentricity, elliptic orbits only (run UpdateStateVector to apply)",
                      0.0, 0.99));
    p.field("SCDyn_P_Inclination", inclination_,
            parameter("rad", "inclination to the J2000 equator (run UpdateStateVector to apply)",
                      0.0, std::numbers::pi));
    p.field("SCDyn_P_RAAN", raan_,
            parameter("rad", "right ascension of the ascending node, J2000 (run UpdateStateVector)",
                      -2 * std::numbers::pi, 2 * std::numbers::pi));
    p.field("SCDyn_P_ArgPerigee", argPerigee_,
            parameter("rad", "argument of perigee (run UpdateStateVector to apply)",
                      -2 * std::numbers::pi, 2 * std::numbers::pi));
    p.field("SCDyn_P_MeanAnomaly", meanAnomaly_,
            parameter("rad", "mean anomaly at the epoch (run UpdateStateVector to apply)",
                      -2 * std::numbers::pi, 2 * std::numbers::pi));
    p.array("SCDyn_P_Inertia", inertiaValues_,
            parameter("kg m^2",
                      "inertia tensor about the centre of mass in body axes, 9 values "
                      "row-major; symmetric positive definite",
                      -kInf, kInf));
    p.enumeration("SCDyn_P_Solver", solverKind_,
                  {.description = "attitude integrator: fixed-step RK4 or SUNDIALS CVODE",
                   .kind = FieldKind::Parameter,
                   .enumNames = {"RK4", "CVODE"}});
    p.enumeration("SCDyn_P_CvodeMethod", cvodeMethod_,
                  {.description = "CVODE method: Adams (non-stiff, fixed-point iteration) or BDF "
                                  "(stiff, Newton with a dense linear solver)",
                   .kind = FieldKind::Parameter,
                   .enumNames = {"Adams", "BDF"}});
    p.field("SCDyn_P_Step", step_, parameter("s", "RK4 step; the longest CVODE step", 1e-6, 10.0));
    p.field("SCDyn_P_RelativeTolerance", relativeTolerance_,
            parameter("", "CVODE relative tolerance", 1e-15, 1e-2));
    p.field("SCDyn_P_AbsoluteTolerance", absoluteTolerance_,
            parameter("", "CVODE absolute tolerance (quaternion and rad/s)", 1e-18, 1e-2));

    p.field("SCDyn_U_Torque_B", torque_,
            {.unit = "N m",
             .description = "commanded torque on the body, body frame",
             .kind = FieldKind::Input});
    p.field("SCDyn_U_PerturbationTorque_B", perturbationTorque_,
            {.unit = "N m",
             .description = "environmental perturbation torque, body frame",
             .kind = FieldKind::Input});
    p.field("SCDyn_U_WheelMomentum_B", wheelMomentum_,
            {.unit = "N m s",
             .description = "angular momentum stored in wheels, body frame (gyroscopic coupling)",
             .kind = FieldKind::Input});

    p.field("SCDyn_Y_Attitude_J", attitude_,
            {.description = "attitude quaternion x,y,z,w of the body frame relative to J2000 "
                            "(identity: body axes along J2000); normalised at each Step",
             .kind = FieldKind::Output,
             .state = true});
    p.field("SCDyn_Y_Rate_B", rate_,
            {.unit = "rad/s",
             .description = "body angular rate relative to J2000, body frame",
             .kind = FieldKind::Output,
             .state = true});
    p.field("SCDyn_Y_Position_J", position_,
            {.unit = "m",
             .description = "position of the centre of mass, J2000",
             .kind = FieldKind::Output,
             .state = true});
    p.field("SCDyn_Y_Velocity_J", velocity_,
            {.unit = "m/s",
             .description = "velocity of the centre of mass, J2000",
             .kind = FieldKind::Output,
             .state = true});
    p.field("SCDyn_Y_AngularMomentum_J", angularMomentum_,
            {.unit = "N m s",
             .description = "total angular momentum (body and wheels), J2000",
             .kind = FieldKind::Output});
    p.field("SCDyn_Y_RotationalEnergy", rotationalEnergy_,
            {.unit = "J",
             .description = "rotational kinetic energy of the body, w.I.w/2",
             .kind = FieldKind::Output});
    p.field("SCDyn_Y_OrbitalEnergy", orbitalEnergy_,
            {.unit = "J/kg",
             .description = "specific orbital energy v^2/2 - mu/r",
             .kind = FieldKind::Output});

    // The state integrates from the model's own memory (a forced state output is what readers
    // see, not where the body is); the derived outputs follow the state readers see.
    const std::vector<std::string> rotation = {"SCDyn_U_Torque_B",
                                               "SCDyn_U_PerturbationTorque_B",
                                               "SCDyn_U_WheelMomentum_B",
                                               "SCDyn_P_Inertia",
                                               "SCDyn_P_Solver",
                                               "SCDyn_P_CvodeMethod",
                                               "SCDyn_P_Step",
                                               "SCDyn_P_RelativeTolerance",
                                               "SCDyn_P_AbsoluteTolerance"};
    p.dependsOn("SCDyn_Y_Attitude_J", rotation);
    p.dependsOn("SCDyn_Y_Rate_B", rotation);
    const std::vector<std::string> elements = {"SCDyn_P_SemiMajorAxis", "SCDyn_P_Eccentricity",
                                               "SCDyn_P_Inclination",   "SCDyn_P_RAAN",
                                               "SCDyn_P_ArgPerigee",    "SCDyn_P_MeanAnomaly"};
    p.dependsOn("SCDyn_Y_Position_J", elements);  // through UpdateStateVector
    p.dependsOn("SCDyn_Y_Velocity_J", elements);
    p.dependsOn("SCDyn_Y_AngularMomentum_J", {"SCDyn_Y_Attitude_J", "SCDyn_Y_Rate_B",
                                              "SCDyn_U_WheelMomentum_B", "SCDyn_P_Inertia"});
    p.dependsOn("SCDyn_Y_RotationalEnergy", {"SCDyn_Y_Rate_B", "SCDyn_P_Inertia"});
    p.dependsOn("SCDyn_Y_OrbitalEnergy", {"SCDyn_Y_Position_J", "SCDyn_Y_Velocity_J"});

    p.entryPoint(
        "Step", [this] { step(); },
        "propagate attitude and orbit from the last run to the current time");
    p.entryPoint(
        "UpdateStateVector", [this] { updateStateVector(); },
        "recompute position and velocity from the six orbital elements");
}

void SCDynamics::initialise() {
    lastTime_ = time().simulationTime();
    updateStateVector();
    loadInertia();
    updateDerivedOutputs();
}

void SCDynamics::updateStateVector() {
    const OrbitState state = elementsToState(
        {semiMajorAxis_, eccentricity_, inclination_, raan_, argPerigee_, meanAnomaly_},
        kEarthGravitationalParameter);
    position_ = state.position;
    velocity_ = state.velocity;
    orbitalEnergy_ = specificOrbitalEnergy({effective(position_), effective(velocity_)},
                                           kEarthGravitationalParameter);
}

void SCDynamics::loadInertia() {
    const Eigen::Matrix3d inertia =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(inertiaValues_.data());
    const double scale = inertia.norm();
    if (!((inertia - inertia.transpose()).norm() <= 1e-12 * scale))
        throw std::runtime_error("SCDyn_P_Inertia is not symmetric");
    const Eigen::LLT<Eigen::Matrix3d> cholesky(inertia);
    if (cholesky.info() != Eigen::Success)
        throw std::runtime_error("SCDyn_P_Inertia is not positive definite");
    inertia_ = inertia;
    inverseInertia_ = cholesky.solve(Eigen::Matrix3d::Identity());
}

void SCDynamics::attitudeDerivative(Eigen::Ref<const Eigen::VectorXd> x,
                                    Eigen::Ref<Eigen::VectorXd> dxdt) const {
    const Eigen::Map<const Eigen::Quaterniond> q(x.data());
    const Eigen::Vector3d w = x.segment<3>(4);
    const Eigen::Quaterniond qDot = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
    dxdt.head<4>() = 0.5 * qDot.coeffs();
    const Eigen::Vector3d momentum = inertia_ * w + wheelMomentum_;
    dxdt.segment<3>(4) = inverseInertia_ * (appliedTorque_ - w.cross(momentum));
}

ISolver& SCDynamics::solver() {
    const SolverChoice wanted{solverKind_, cvodeMethod_, step_, relativeTolerance_,
                              absoluteTolerance_};
    if (solver_ && wanted == solverChoice_) return *solver_;
    auto derivative = [this](double, Eigen::Ref<const Eigen::VectorXd> x,
                             Eigen::Ref<Eigen::VectorXd> dxdt) { attitudeDerivative(x, dxdt); };
    if (solverKind_ == Cvode) {
        solver_ = std::make_unique<CvodeSolver>(
            derivative, static_cast<std::size_t>(kAttitudeStateSize),
            CvodeSettings{.method = cvodeMethod_ == 1 ? CvodeMethod::Bdf : CvodeMethod::Adams,
                          .relativeTolerance = relativeTolerance_,
                          .absoluteTolerance = absoluteTolerance_,
                          .maxStep = step_});
    } else {
        solver_ = std::make_unique<Rk4Solver>(derivative, step_);
    }
    solverChoice_ = wanted;
    return *solver_;
}

void SCDynamics::step() {
    const Nanoseconds now = time().simulationTime();
    const double dt = nanosecondsToSeconds(now - lastTime_);
    loadInertia();  // a steerable parameter; checked each Step so a bad value holds the run
    // A set may leave the quaternion unnormalised; it is read as given and normalised here.
    if (!(attitude_.norm() > 0.0)) throw std::runtime_error("SCDyn_Y_Attitude_J is zero");
    attitude_.normalize();
    if (dt > 0.0) {
        appliedTorque_ = torque_ + perturbationTorque_;
        attitudeState_.head<4>() = attitude_.coeffs();
        attitudeState_.segment<3>(4) = rate_;
        solver().integrate(nanosecondsToSeconds(lastTime_), nanosecondsToSeconds(now),
                           attitudeState_);
        attitude_.coeffs() = attitudeState_.head<4>();
        attitude_.normalize();
        rate_ = attitudeState_.segment<3>(4);

        const OrbitState orbit =
            propagateTwoBody({position_, velocity_}, dt, kEarthGravitationalParameter);
        position_ = orbit.position;
        velocity_ = orbit.velocity;
    }
    lastTime_ = now;
    updateDerivedOutputs();
}

void SCDynamics::updateDerivedOutputs() {
    // From the state readers see, so a forced attitude, rate, position or velocity moves them.
    const Eigen::Vector3d rate = effective(rate_);
    const Eigen::Vector3d bodyMomentum = inertia_ * rate;
    angularMomentum_ = effective(attitude_).normalized() * (bodyMomentum + wheelMomentum_);
    rotationalEnergy_ = 0.5 * rate.dot(bodyMomentum);
    orbitalEnergy_ = specificOrbitalEnergy({effective(position_), effective(velocity_)},
                                           kEarthGravitationalParameter);
}

}  // namespace leme::models
