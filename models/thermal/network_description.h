#pragma once
// A lumped-parameter thermal network as a scenario describes it (docs/thermal.md): diffusion
// nodes (a heat capacity and a temperature), boundary nodes (a fixed temperature: deep space at
// 3 K), linear conductors (G = k·A/L, W/K), radiation conductors (σ·ε·A·F), heat loads by name
// (heaters: an input each) and absorbed sunlight (α·A·S). Kelvin and SI throughout.
//
// The lines are those of the model block that are not FIELD = VALUE, read before the model
// publishes, so the number of nodes sizes its fields. Every error names the word at fault.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kernel/scenario_parser.h"

namespace leme::models::thermal {

struct NetworkNode {
    std::string name;
    bool boundary = false;
    double capacitance = 0.0;  // J/K, diffusion nodes
    double temperature = 0.0;  // K: the initial one (diffusion) or the fixed one (boundary)
};

enum class ConductorKind { Linear, Radiation };

struct NetworkConductor {
    ConductorKind kind = ConductorKind::Linear;
    std::size_t a = 0;  // node indices
    std::size_t b = 0;
    double value = 0.0;  // Linear: G in W/K. Radiation: A·F in m^2 (σ and ε apply when solved)
    std::optional<double> emissivity;  // Radiation: its own ε; else the network's parameter
};

struct NetworkLoad {  // an input Thermal_U_Load_<name>, in W
    std::string name;
    std::size_t node = 0;
    double power = 0.0;  // initial value
};

struct SolarLoad {  // α·A·S·(1 − shadow)·(1 AU / d)^2 on a node
    std::size_t node = 0;
    double area = 0.0;                   // projected area facing the Sun, m^2
    std::optional<double> absorptivity;  // its own α; else the network's parameter
};

// How an Earth load's view factor F to the Earth comes about, r being the distance from the
// Earth's centre and R its radius: a flat plate facing nadir sees F = (R/r)^2, a sphere
// F = (1 − √(1 − (R/r)^2)) / 2 (both exact for a spherical Earth); or F given and fixed.
enum class EarthView { NadirPlate, Sphere, Fixed };

struct EarthLoad {  // the Earth's infrared ε·A·F·q_IR and albedo α·A·F·a·S·max(0, cos θ) on a node
    std::size_t node = 0;
    double area = 0.0;  // m^2: the plate's face, or the sphere's whole surface 4πR²
    EarthView view = EarthView::NadirPlate;
    double viewFactor = 0.0;             // Fixed only
    std::optional<double> absorptivity;  // its own α for the albedo; else the network's
    std::optional<double> emissivity;    // its own ε for the infrared; else the network's
};

struct NetworkDescription {
    std::vector<NetworkNode> nodes;  // in declaration order: diffusion nodes keep this order
    std::vector<NetworkConductor> conductors;
    std::vector<NetworkLoad> loads;
    std::vector<SolarLoad> solar;
    std::vector<EarthLoad> earth;

    std::size_t diffusionCount() const;
    std::size_t boundaryCount() const;
    std::optional<std::size_t> find(const std::string& name) const;

    // The network of a ThermalNetwork given no description lines: Table 6.10's isothermal tank
    // (a sphere of 0.1 m, ρ 8304 kg/m^3, Cp 800 J/(kg·K), at 273.15 K, radiating from 4πr² to
    // deep space at 3 K, lit on πr²) with a heater load "Heater" of 0 W on it.
    static NetworkDescription reference();
};

// Reads description lines into `out` (which should be empty). Returns every problem found;
// `block` is the model line, for problems of the whole network (no diffusion node).
std::vector<DescriptionError> parseNetwork(const std::vector<DescriptionLine>& lines,
                                           const SourceLocation& block, NetworkDescription& out);

}  // namespace leme::models::thermal
