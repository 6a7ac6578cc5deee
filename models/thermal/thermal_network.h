#pragma once
// ThermalNetwork: a lumped-parameter thermal network (SINDA/FLUINT's kind, thesis 6.12) solved
// by SUNDIALS CVODE inside the simulation. The scenario describes the network in the model's
// block (docs/thermal.md); the model publishes one temperature per diffusion node
// (Thermal_Y_Temperature, node k of a chain T at index k-1), an input per heat load
// (Thermal_U_Load_<name>, W), a parameter per boundary node (Thermal_P_Boundary_<name>, K), the
// Sun's and the spacecraft's positions for its solar and Earth loads (infrared and albedo), the
// heat flows, the energy balance and the solver's counts.
//
// Time: each Step advances the network from the last time it ran to the current time, with
// the inputs read at this Step held over that interval (design.md); CVODE takes its own steps
// inside it. So the task period is the output step: Thermal_P_SimTimeStep names it, and an
// adapter with `reschedule TASK` keeps the two together (thesis Fig 6.52's specialised trigger).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kernel/model.h"
#include "kernel/scenario_parser.h"
#include "kernel/sim_time.h"
#include "models/thermal/network_description.h"
#include "models/thermal/network_solver.h"

namespace leme::models::thermal {

inline constexpr double kStefanBoltzmann = 5.670374419e-8;  // W/(m^2 K^4), CODATA 2018 (exact)

class ThermalNetwork : public Model, public ScenarioDescribed {
  public:
    explicit ThermalNetwork(std::string name);  // the reference network until described
    ~ThermalNetwork() override;

    std::vector<DescriptionError> describe(const std::vector<DescriptionLine>& lines,
                                           const SourceLocation& block) override;
    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override;
    void restore(StateReader& reader) override;
    void step();  // entry point "Step"

    const NetworkDescription& network() const { return network_; }

  private:
    void buildEquations();     // structure and values from the description and the parameters
    void updateEquations();    // the values that parameters and inputs change
    NetworkSolver& solver();   // made again when the linear solver or a tolerance changes
    void updateOutputs();      // flows and powers from the temperatures readers see
    double solarFlux() const;  // W/m^2 at the spacecraft: S·(1 − shadow)·(1 AU / d)^2
    void addEarthLoads();      // the Earth's infrared and albedo into the node powers

    NetworkDescription network_;
    std::vector<std::size_t> diffusionOf_;    // node index -> diffusion index (boundaries: npos)
    std::vector<std::size_t> boundaryOf_;     // node index -> boundary index
    std::vector<std::size_t> conductorEdge_;  // conductor -> its edge in equations_ (or npos)

    // Parameters
    double simTimeStep_ = 10.0;                // Thermal_P_SimTimeStep, s
    double emissivity_ = 1.0;                  // Thermal_P_Emissivity
    double absorptivity_ = 1.0;                // Thermal_P_Absorptivity
    double solarConstant_ = 1361.0;            // Thermal_P_SolarConstant, W/m^2 at 1 AU
    double earthInfrared_ = 237.0;             // Thermal_P_EarthInfrared, W/m^2 at the Earth
    double albedo_ = 0.30;                     // Thermal_P_Albedo
    double earthRadius_ = 6378137.0;           // Thermal_P_EarthRadius, m (WGS-84 equatorial)
    double relativeTolerance_ = 1e-6;          // Thermal_P_RelativeTolerance
    double absoluteTolerance_ = 1e-6;          // Thermal_P_AbsoluteTolerance, K
    std::int32_t linearSolver_ = 0;            // Thermal_P_LinearSolver (LinearSolverKind)
    std::vector<double> boundaryTemperature_;  // Thermal_P_Boundary_<name>, K
    // Inputs
    std::vector<double> load_;                               // Thermal_U_Load_<name>, W
    Eigen::Vector3d sunPosition_{1.495978707e11, 0.0, 0.0};  // Thermal_U_SunPosition_J, m
    Eigen::Vector3d position_{0.0, 0.0, 0.0};                // Thermal_U_Position_J, m
    double shadowFraction_ = 0.0;                            // Thermal_U_ShadowFraction
    // Outputs
    std::vector<double> temperature_;     // Thermal_Y_Temperature, K (state)
    std::vector<double> nodeFlow_;        // Thermal_Y_NodeFlow, W into each node
    double loadPower_ = 0.0;              // Thermal_Y_LoadPower, W
    double solarPower_ = 0.0;             // Thermal_Y_SolarPower, W
    double earthInfraredPower_ = 0.0;     // Thermal_Y_EarthInfraredPower, W
    double albedoPower_ = 0.0;            // Thermal_Y_AlbedoPower, W
    double radiatedPower_ = 0.0;          // Thermal_Y_RadiatedPower, W
    double conductedPower_ = 0.0;         // Thermal_Y_ConductedPower, W
    double energyIn_ = 0.0;               // Thermal_Y_EnergyIn, J (state)
    double energyStored_ = 0.0;           // Thermal_Y_EnergyStored, J
    double energyRadiated_ = 0.0;         // Thermal_Y_EnergyRadiated, J (state)
    double energyConducted_ = 0.0;        // Thermal_Y_EnergyConducted, J (state)
    double interval_ = 0.0;               // Thermal_Y_Interval, s
    std::int64_t steps_ = 0;              // Thermal_Y_SolverSteps (state)
    std::int64_t rightHandSides_ = 0;     // Thermal_Y_RhsEvaluations (state)
    std::int64_t jacobians_ = 0;          // Thermal_Y_JacobianEvaluations (state)
    std::int64_t errorTestFailures_ = 0;  // Thermal_Y_ErrorTestFailures (state)
    std::int64_t nonlinearFailures_ = 0;  // Thermal_Y_NonlinearFailures (state)
    std::int32_t solverInUse_ = 1;        // Thermal_Y_LinearSolver

    // Private state (store/restore)
    Nanoseconds lastTime_ = 0;
    std::vector<double> initialTemperature_;  // at Initialise: the zero of the stored energy

    NetworkEquations equations_;
    std::unique_ptr<NetworkSolver> solver_;
    struct Choice {
        std::int32_t kind = -1;
        double relative = 0.0;
        double absolute = 0.0;
        bool operator==(const Choice&) const = default;
    } solverChoice_;
    const Field* temperatureField_ = nullptr;
    int offStepIntervals_ = 0;  // consecutive intervals not of Thermal_P_SimTimeStep (a log)
};

}  // namespace leme::models::thermal
