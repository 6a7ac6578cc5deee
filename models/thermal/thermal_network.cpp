#include "models/thermal/thermal_network.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "kernel/logger.h"
#include "kernel/time_keeper.h"

namespace leme::models::thermal {

namespace {

constexpr double kAstronomicalUnit = 1.495978707e11;  // m, as models/environment uses
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// "T.1..T.500, Space": the nodes in order, runs of PREFIX.k with consecutive k joined.
std::string nodeList(const NetworkDescription& net, bool boundaries) {
    std::vector<std::string> names;
    for (const auto& node : net.nodes) {
        if (node.boundary == boundaries) names.push_back(node.name);
    }
    auto split = [](const std::string& s, std::string& prefix, long& k) {
        const auto dot = s.rfind('.');
        if (dot == std::string::npos || dot + 1 >= s.size()) return false;
        prefix = s.substr(0, dot);
        const std::string digits = s.substr(dot + 1);
        if (digits.find_first_not_of("0123456789") != std::string::npos) return false;
        k = std::stol(digits);
        return true;
    };
    std::string out;
    for (std::size_t i = 0; i < names.size();) {
        std::string prefix, next;
        long k = 0, m = 0;
        std::size_t j = i;
        if (split(names[i], prefix, k)) {
            while (j + 1 < names.size() && split(names[j + 1], next, m) && next == prefix &&
                   m == k + static_cast<long>(j + 1 - i))
                ++j;
        }
        out += (out.empty() ? "" : ", ") + names[i] + (j > i ? ".." + names[j] : "");
        i = j + 1;
    }
    return out;
}

}  // namespace

ThermalNetwork::ThermalNetwork(std::string name)
    : Model(std::move(name)), network_(NetworkDescription::reference()) {}

ThermalNetwork::~ThermalNetwork() = default;

std::vector<DescriptionError> ThermalNetwork::describe(const std::vector<DescriptionLine>& lines,
                                                       const SourceLocation& block) {
    NetworkDescription described;
    auto errors = parseNetwork(lines, block, described);
    if (errors.empty()) network_ = std::move(described);
    return errors;
}

void ThermalNetwork::publish(Publisher& p) {
    // The network is fixed from here on: size the fields and the equations.
    diffusionOf_.assign(network_.nodes.size(), kNone);
    boundaryOf_.assign(network_.nodes.size(), kNone);
    std::size_t diffusion = 0, boundary = 0;
    for (std::size_t i = 0; i < network_.nodes.size(); ++i) {
        if (network_.nodes[i].boundary) {
            boundaryOf_[i] = boundary++;
        } else {
            diffusionOf_[i] = diffusion++;
        }
    }
    temperature_.clear();
    boundaryTemperature_.clear();
    for (const auto& node : network_.nodes) {
        (node.boundary ? boundaryTemperature_ : temperature_).push_back(node.temperature);
    }
    nodeFlow_.assign(temperature_.size(), 0.0);
    load_.clear();
    for (const auto& l : network_.loads) load_.push_back(l.power);
    buildEquations();

    p.field("Thermal_P_SimTimeStep", simTimeStep_,
            {.unit = "s",
             .description = "output step: the period of the task that runs Step (thesis Fig "
                            "6.52); an adapter with `reschedule TASK` changes both",
             .kind = FieldKind::Parameter,
             .min = 1e-3,
             .max = 1e6});
    p.field("Thermal_P_Emissivity", emissivity_,
            {.description = "emissivity ε of the radiation conductors that give none of their own",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.0});
    p.field("Thermal_P_Absorptivity", absorptivity_,
            {.description = "solar absorptivity α of the solar loads that give none of their own",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.0});
    p.field("Thermal_P_SolarConstant", solarConstant_,
            {.unit = "W/m^2",
             .description = "solar irradiance at 1 AU, scaled by (1 AU / Sun distance)^2",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1e5});
    p.field("Thermal_P_EarthInfrared", earthInfrared_,
            {.unit = "W/m^2",
             .description = "infrared the Earth emits (its mean outgoing longwave flux), on the "
                            "nodes of the earth lines as ε·A·F·q",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1e4});
    p.field("Thermal_P_Albedo", albedo_,
            {.description = "the Earth's mean albedo a: sunlight it reflects, on the nodes of "
                            "the earth lines as α·A·F·a·S·max(0, cos θ)",
             .kind = FieldKind::Parameter,
             .min = 0.0,
             .max = 1.0});
    p.field("Thermal_P_EarthRadius", earthRadius_,
            {.unit = "m",
             .description = "the Earth's radius R for the view factors of the earth lines",
             .kind = FieldKind::Parameter,
             .min = 1.0});
    p.field("Thermal_P_RelativeTolerance", relativeTolerance_,
            {.description = "CVODE relative tolerance",
             .kind = FieldKind::Parameter,
             .min = 1e-14,
             .max = 1e-2});
    p.field("Thermal_P_AbsoluteTolerance", absoluteTolerance_,
            {.unit = "K",
             .description = "CVODE absolute tolerance on each temperature (C times it, in J, "
                            "on each node's energy sent to the boundaries)",
             .kind = FieldKind::Parameter,
             .min = 1e-14,
             .max = 10.0});
    p.enumeration("Thermal_P_LinearSolver", linearSolver_,
                  {.description = "Newton's linear solver: Auto (Band for a band of at most 8, "
                                  "else Sparse), Band, Sparse (KLU) or Dense",
                   .kind = FieldKind::Parameter,
                   .enumNames = {"Auto", "Band", "Sparse", "Dense"}});
    for (std::size_t i = 0; i < network_.nodes.size(); ++i) {
        const auto& node = network_.nodes[i];
        if (!node.boundary) continue;
        p.field("Thermal_P_Boundary_" + node.name, boundaryTemperature_[boundaryOf_[i]],
                {.unit = "K",
                 .description = "fixed temperature of the boundary node " + node.name,
                 .kind = FieldKind::Parameter,
                 .min = 0.0});
    }
    for (std::size_t l = 0; l < network_.loads.size(); ++l) {
        const auto& load = network_.loads[l];
        p.field("Thermal_U_Load_" + load.name, load_[l],
                {.unit = "W",
                 .description = "heat load " + load.name + " on node " +
                                network_.nodes[load.node].name + ", held over each interval",
                 .kind = FieldKind::Input});
    }
    p.field("Thermal_U_SunPosition_J", sunPosition_,
            {.unit = "m",
             .description = "Sun position from the Earth centre, J2000 (1 AU on +X unlinked)",
             .kind = FieldKind::Input});
    p.field("Thermal_U_Position_J", position_,
            {.unit = "m",
             .description = "spacecraft position from the Earth centre, J2000",
             .kind = FieldKind::Input});
    p.field("Thermal_U_ShadowFraction", shadowFraction_,
            {.unit = "-",
             .description = "fraction of the Sun's disc hidden (Eclipse_Y_ShadowFraction)",
             .kind = FieldKind::Input,
             .min = 0.0,
             .max = 1.0});
    p.array("Thermal_Y_Temperature", temperature_,
            {.unit = "K",
             .description = "temperature of each diffusion node, in the order declared: " +
                            nodeList(network_, false),
             .kind = FieldKind::Output,
             .min = 0.0,
             .state = true});
    temperatureField_ = &field("Thermal_Y_Temperature");
    p.array("Thermal_Y_NodeFlow", nodeFlow_,
            {.unit = "W",
             .description = "net heat into each diffusion node (C dT/dt): conductors, loads, "
                            "sunlight",
             .kind = FieldKind::Output});
    p.field("Thermal_Y_LoadPower", loadPower_,
            {.unit = "W", .description = "sum of the heat loads", .kind = FieldKind::Output});
    p.field("Thermal_Y_SolarPower", solarPower_,
            {.unit = "W",
             .description = "sunlight absorbed: Σ α·A·S·(1 − shadow)·(1 AU / d)^2",
             .kind = FieldKind::Output});
    p.field("Thermal_Y_EarthInfraredPower", earthInfraredPower_,
            {.unit = "W",
             .description = "the Earth's infrared absorbed: Σ ε·A·F·q (0 with no position)",
             .kind = FieldKind::Output});
    p.field("Thermal_Y_AlbedoPower", albedoPower_,
            {.unit = "W",
             .description = "the Earth's albedo absorbed: Σ α·A·F·a·S·(1 AU / d_Sun)²·max(0, "
                            "cos θ), θ the Sun's angle from the zenith below the spacecraft",
             .kind = FieldKind::Output});
    p.field("Thermal_Y_RadiatedPower", radiatedPower_,
            {.unit = "W",
             .description = "radiated to the boundary nodes (deep space): Σ σ·ε·A·F·(T⁴ − Tb⁴)",
             .kind = FieldKind::Output});
    p.field("Thermal_Y_ConductedPower", conductedPower_,
            {.unit = "W",
             .description = "conducted to the boundary nodes: Σ G·(T − Tb)",
             .kind = FieldKind::Output});
    p.field("Thermal_Y_EnergyIn", energyIn_,
            {.unit = "J",
             .description = "heat loads, sunlight and the Earth's infrared and albedo put in "
                            "since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Thermal_Y_EnergyStored", energyStored_,
            {.unit = "J",
             .description = "Σ C·(T − T at Initialise): in = stored + radiated + conducted",
             .kind = FieldKind::Output});
    p.field("Thermal_Y_EnergyRadiated", energyRadiated_,
            {.unit = "J",
             .description = "radiated to the boundary nodes since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Thermal_Y_EnergyConducted", energyConducted_,
            {.unit = "J",
             .description = "conducted to the boundary nodes since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Thermal_Y_Interval", interval_,
            {.unit = "s",
             .description = "the interval the last Step advanced (the task period in effect)",
             .kind = FieldKind::Output});
    p.field("Thermal_Y_SolverSteps", steps_,
            {.description = "CVODE internal steps since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Thermal_Y_RhsEvaluations", rightHandSides_,
            {.description = "right-hand side evaluations since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Thermal_Y_JacobianEvaluations", jacobians_,
            {.description = "analytic Jacobian evaluations since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Thermal_Y_ErrorTestFailures", errorTestFailures_,
            {.description = "CVODE steps rejected by the local error test since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.field("Thermal_Y_NonlinearFailures", nonlinearFailures_,
            {.description = "Newton iterations that failed to converge since Initialise",
             .kind = FieldKind::Output,
             .state = true});
    p.enumeration("Thermal_Y_LinearSolver", solverInUse_,
                  {.description = "the linear solver in use (Auto resolved)",
                   .kind = FieldKind::Output,
                   .enumNames = {"Auto", "Band", "Sparse", "Dense"}});

    std::vector<std::string> inputs = {
        "Thermal_P_Emissivity",    "Thermal_P_Absorptivity", "Thermal_P_SolarConstant",
        "Thermal_P_EarthInfrared", "Thermal_P_Albedo",       "Thermal_P_EarthRadius",
        "Thermal_U_SunPosition_J", "Thermal_U_Position_J",   "Thermal_U_ShadowFraction"};
    std::vector<std::string> loads;
    for (const auto& node : network_.nodes) {
        if (node.boundary) inputs.push_back("Thermal_P_Boundary_" + node.name);
    }
    for (const auto& l : network_.loads) {
        inputs.push_back("Thermal_U_Load_" + l.name);
        loads.push_back("Thermal_U_Load_" + l.name);
    }
    p.dependsOn("Thermal_Y_Temperature", inputs);
    auto withTemperature = inputs;
    withTemperature.push_back("Thermal_Y_Temperature");
    p.dependsOn("Thermal_Y_NodeFlow", withTemperature);
    p.dependsOn("Thermal_Y_LoadPower", loads);
    const std::vector<std::string> sunlight = {"Thermal_P_Absorptivity", "Thermal_P_SolarConstant",
                                               "Thermal_U_SunPosition_J", "Thermal_U_Position_J",
                                               "Thermal_U_ShadowFraction"};
    p.dependsOn("Thermal_Y_SolarPower", sunlight);
    const std::vector<std::string> earthward = {"Thermal_P_EarthInfrared", "Thermal_P_EarthRadius",
                                                "Thermal_P_Emissivity", "Thermal_U_Position_J"};
    p.dependsOn("Thermal_Y_EarthInfraredPower", earthward);
    const std::vector<std::string> albedo = {"Thermal_P_Albedo",        "Thermal_P_EarthRadius",
                                             "Thermal_P_Absorptivity",  "Thermal_P_SolarConstant",
                                             "Thermal_U_SunPosition_J", "Thermal_U_Position_J"};
    p.dependsOn("Thermal_Y_AlbedoPower", albedo);
    auto energyIn = sunlight;
    energyIn.insert(energyIn.end(), earthward.begin(), earthward.end());
    energyIn.insert(energyIn.end(), albedo.begin(), albedo.end());
    energyIn.insert(energyIn.end(), loads.begin(), loads.end());
    std::vector<std::string> radiated = {"Thermal_Y_Temperature", "Thermal_P_Emissivity"};
    std::vector<std::string> conducted = {"Thermal_Y_Temperature"};
    for (const auto& node : network_.nodes) {
        if (!node.boundary) continue;
        radiated.push_back("Thermal_P_Boundary_" + node.name);
        conducted.push_back("Thermal_P_Boundary_" + node.name);
    }
    p.dependsOn("Thermal_Y_RadiatedPower", radiated);
    p.dependsOn("Thermal_Y_ConductedPower", conducted);
    p.dependsOn("Thermal_Y_EnergyStored", {"Thermal_Y_Temperature"});
    p.dependsOn("Thermal_Y_EnergyIn", energyIn);  // what goes in, not how it leaves
    p.dependsOn("Thermal_Y_EnergyRadiated", inputs);
    p.dependsOn("Thermal_Y_EnergyConducted", inputs);
    p.entryPoint(
        "Step", [this] { step(); },
        "advance the network from the last run to the current time (CVODE BDF)");
}

void ThermalNetwork::buildEquations() {
    NetworkEquations& eq = equations_;
    eq.resize(temperature_.size());
    eq.edges.clear();
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> edgeOf;
    for (std::size_t i = 0; i < network_.nodes.size(); ++i) {
        if (diffusionOf_[i] != kNone)
            eq.capacitance[diffusionOf_[i]] = network_.nodes[i].capacitance;
    }
    conductorEdge_.assign(network_.conductors.size(), kNone);
    for (std::size_t k = 0; k < network_.conductors.size(); ++k) {
        const auto& c = network_.conductors[k];
        const std::size_t a = diffusionOf_[c.a];
        const std::size_t b = diffusionOf_[c.b];
        if (a != kNone && b != kNone) {
            const auto key = std::minmax(a, b);
            if (!edgeOf.count(key)) {
                edgeOf[key] = eq.edges.size();
                eq.edges.push_back({key.first, key.second, 0.0, 0.0});
            }
            conductorEdge_[k] = edgeOf[key];
            continue;
        }
        const std::size_t node = a != kNone ? a : b;
        (c.kind == ConductorKind::Linear ? eq.hasLinearSink : eq.hasRadiationSink)[node] = true;
    }
    updateEquations();
}

double ThermalNetwork::solarFlux() const {
    const double distance = (sunPosition_ - position_).norm();
    if (!(distance > 0.0)) return 0.0;
    const double lit = 1.0 - std::clamp(shadowFraction_, 0.0, 1.0);
    const double au = kAstronomicalUnit / distance;
    return solarConstant_ * lit * au * au;
}

void ThermalNetwork::updateEquations() {
    NetworkEquations& eq = equations_;
    std::fill(eq.sinkG.begin(), eq.sinkG.end(), 0.0);
    std::fill(eq.sinkGT.begin(), eq.sinkGT.end(), 0.0);
    std::fill(eq.sinkK.begin(), eq.sinkK.end(), 0.0);
    std::fill(eq.sinkKT4.begin(), eq.sinkKT4.end(), 0.0);
    std::fill(eq.power.begin(), eq.power.end(), 0.0);
    for (auto& e : eq.edges) e.g = e.k = 0.0;
    for (std::size_t n = 0; n < network_.conductors.size(); ++n) {
        const auto& c = network_.conductors[n];
        const std::size_t a = diffusionOf_[c.a];
        const std::size_t b = diffusionOf_[c.b];
        const double k = c.kind == ConductorKind::Radiation
                             ? kStefanBoltzmann * c.emissivity.value_or(emissivity_) * c.value
                             : 0.0;
        const double g = c.kind == ConductorKind::Linear ? c.value : 0.0;
        if (a != kNone && b != kNone) {
            auto& edge = eq.edges[conductorEdge_[n]];
            edge.g += g;
            edge.k += k;
            continue;
        }
        const std::size_t node = a != kNone ? a : b;
        const double tb = boundaryTemperature_[boundaryOf_[a != kNone ? c.b : c.a]];
        eq.sinkG[node] += g;
        eq.sinkGT[node] += g * tb;
        eq.sinkK[node] += k;
        eq.sinkKT4[node] += k * tb * tb * tb * tb;
    }
    loadPower_ = 0.0;
    for (std::size_t l = 0; l < network_.loads.size(); ++l) {
        eq.power[diffusionOf_[network_.loads[l].node]] += load_[l];
        loadPower_ += load_[l];
    }
    const double flux = solarFlux();
    solarPower_ = 0.0;
    for (const auto& s : network_.solar) {
        const double absorbed = s.absorptivity.value_or(absorptivity_) * s.area * flux;
        eq.power[diffusionOf_[s.node]] += absorbed;
        solarPower_ += absorbed;
    }
    addEarthLoads();
}

void ThermalNetwork::addEarthLoads() {
    earthInfraredPower_ = 0.0;
    albedoPower_ = 0.0;
    const double r = position_.norm();
    if (network_.earth.empty() || !(r > earthRadius_)) return;  // unlinked: no Earth
    const double ratio = earthRadius_ / r;
    const double sunDistance = sunPosition_.norm();
    // Albedo: the sunlight the Earth gets, a of it reflected, seen as from the point below the
    // spacecraft (cos θ of the Sun there; none on the night side): the usual approximation
    // (Gilmore, Spacecraft Thermal Control Handbook, 2002, 2.3), least good near the terminator.
    double reflected = 0.0;
    if (sunDistance > 0.0) {
        const double cosTheta = position_.dot(sunPosition_) / (r * sunDistance);
        const double au = kAstronomicalUnit / sunDistance;
        reflected = albedo_ * solarConstant_ * au * au * std::max(0.0, cosTheta);
    }
    for (const auto& e : network_.earth) {
        double view = e.viewFactor;
        if (e.view == EarthView::NadirPlate) view = ratio * ratio;
        if (e.view == EarthView::Sphere) view = 0.5 * (1.0 - std::sqrt(1.0 - ratio * ratio));
        const double infrared = e.emissivity.value_or(emissivity_) * e.area * view * earthInfrared_;
        const double albedo = e.absorptivity.value_or(absorptivity_) * e.area * view * reflected;
        equations_.power[diffusionOf_[e.node]] += infrared + albedo;
        earthInfraredPower_ += infrared;
        albedoPower_ += albedo;
    }
}

NetworkSolver& ThermalNetwork::solver() {
    const Choice wanted{linearSolver_, relativeTolerance_, absoluteTolerance_};
    if (!solver_ || !(wanted == solverChoice_)) {
        solver_ = std::make_unique<NetworkSolver>(equations_,
                                                  static_cast<LinearSolverKind>(linearSolver_),
                                                  relativeTolerance_, absoluteTolerance_);
        solverChoice_ = wanted;
        solverInUse_ = static_cast<std::int32_t>(solver_->kind());
    }
    return *solver_;
}

void ThermalNetwork::initialise() {
    lastTime_ = time().simulationTime();
    for (double t : temperature_) {
        if (!(t > 0.0)) throw std::runtime_error("Thermal_Y_Temperature must be above 0 K");
    }
    initialTemperature_ = temperature_;
    updateEquations();
    solver();  // made now, so Thermal_Y_LinearSolver shows the choice from the start
    updateOutputs();
}

void ThermalNetwork::updateOutputs() {
    // From the temperatures readers see, so a forced node moves the flows it drives.
    const double* t = temperatureField_ && temperatureField_->anyForced()
                          ? reinterpret_cast<const double*>(temperatureField_->effectiveData())
                          : temperature_.data();
    const NetworkEquations& eq = equations_;
    std::copy(eq.power.begin(), eq.power.end(), nodeFlow_.begin());
    radiatedPower_ = 0.0;
    conductedPower_ = 0.0;
    for (std::size_t i = 0; i < eq.n; ++i) {
        const double t4 = t[i] * t[i] * t[i] * t[i];
        const double radiated = eq.sinkK[i] * t4 - eq.sinkKT4[i];
        const double conducted = eq.sinkG[i] * t[i] - eq.sinkGT[i];
        radiatedPower_ += radiated;
        conductedPower_ += conducted;
        nodeFlow_[i] -= radiated + conducted;
    }
    for (const auto& e : eq.edges) {
        const double ti = t[e.i], tj = t[e.j];
        const double q = e.g * (tj - ti) + e.k * (tj * tj * tj * tj - ti * ti * ti * ti);
        nodeFlow_[e.i] += q;
        nodeFlow_[e.j] -= q;
    }
    energyStored_ = 0.0;
    for (std::size_t i = 0; i < eq.n; ++i) {
        energyStored_ += eq.capacitance[i] * (t[i] - initialTemperature_[i]);
    }
}

void ThermalNetwork::step() {
    const Nanoseconds now = time().simulationTime();
    updateEquations();
    if (now > lastTime_) {
        const double dt = nanosecondsToSeconds(now - lastTime_);
        interval_ = dt;
        // One interval off the step follows every reschedule (to the new grid); two in a row
        // mean the schedule and the step disagree.
        const bool matches = std::abs(dt - simTimeStep_) <= 1e-9 * std::max(1.0, simTimeStep_);
        offStepIntervals_ = matches ? 0 : offStepIntervals_ + 1;
        if (offStepIntervals_ == 2) {
            logger().warning(path(), "advanced " + formatDouble(dt) +
                                         " s while Thermal_P_SimTimeStep is " +
                                         formatDouble(simTimeStep_) +
                                         " s: reschedule the task with the step (an adapter "
                                         "with `reschedule TASK` does both)");
        }
        const IntervalResult r = solver().integrate(equations_, dt, temperature_);
        double power = 0.0;
        for (double p : equations_.power) power += p;
        energyIn_ += power * dt;
        energyRadiated_ += r.radiated;
        energyConducted_ += r.conducted;
        steps_ += r.statistics.steps;
        rightHandSides_ += r.statistics.rightHandSides;
        jacobians_ += r.statistics.jacobians;
        errorTestFailures_ += r.statistics.errorTestFailures;
        nonlinearFailures_ += r.statistics.nonlinearFailures;
        for (std::size_t i = 0; i < network_.nodes.size(); ++i) {
            if (diffusionOf_[i] == kNone) continue;
            const double t = temperature_[diffusionOf_[i]];
            if (!(t > 0.0) || !std::isfinite(t)) {
                throw std::runtime_error("node " + network_.nodes[i].name + " reached " +
                                         formatDouble(t) + " K; tighten the tolerances");
            }
        }
    }
    lastTime_ = now;
    updateOutputs();
}

void ThermalNetwork::store(StateWriter& writer) const {
    writer.write(lastTime_);
    writer.write<std::uint64_t>(initialTemperature_.size());
    for (double t : initialTemperature_) writer.write(t);
}

void ThermalNetwork::restore(StateReader& reader) {
    reader.read(lastTime_);
    const auto n = reader.read<std::uint64_t>();
    if (n != temperature_.size())
        throw std::runtime_error(path() + ": the snapshot's network has " + std::to_string(n) +
                                 " nodes, this one " + std::to_string(temperature_.size()));
    initialTemperature_.resize(n);
    for (double& t : initialTemperature_) reader.read(t);
}

}  // namespace leme::models::thermal
