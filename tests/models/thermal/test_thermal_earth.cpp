// The Earth's infrared and albedo on a network's nodes (the `earth` line, docs/thermal.md): the
// view factor of a nadir-facing plate, F = (R/r)², and of a sphere, F = (1 − √(1 − (R/r)²))/2
// (both exact for a spherical Earth: the view factor of a differential plate or sphere to a
// sphere, Gilmore, Spacecraft Thermal Control Handbook, 2002, ch. 2); absorbed infrared ε·A·F·q_IR;
// albedo α·A·F·a·S·max(0, cos θ); and a plate's equilibrium under them, T⁴ = F·(q_IR +
// (α/ε)·a·S·cos θ)/σ + T_space⁴.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "models/thermal/thermal_network.h"
#include "tests/models/thermal/thermal_rig.h"

namespace leme {

namespace {

using models::thermal::kStefanBoltzmann;
using testing::ScratchFolder;
using testing::ThermalRig;

constexpr double kEarthRadius = 6378137.0;  // m, Thermal_P_EarthRadius's default
constexpr double kOrbitRadius = kEarthRadius + 700e3;
constexpr double kAu = 1.495978707e11;
constexpr double kInfrared = 237.0;  // W/m², Thermal_P_EarthInfrared's default
constexpr double kAlbedo = 0.30;     // Thermal_P_Albedo's default
constexpr double kSolar = 1361.0;    // W/m², Thermal_P_SolarConstant's default
constexpr double kEpsilon = 0.8, kAlpha = 0.5, kArea = 0.01;

// A plate of 0.01 m² facing nadir, radiating from that face to deep space, and a sphere of
// 0.1 m: each its own network, the Sun at 1 AU on +X.
const char* kScenario =
    "model Plate : ThermalNetwork\n"
    "  node P capacitance 10 temperature 250\n"
    "  boundary Space 3\n"
    "  radiation P Space area 0.01\n"
    "  earth P area 0.01\n"
    "  Thermal_P_Emissivity = 0.8\n"
    "  Thermal_P_Absorptivity = 0.5\n"
    "  Thermal_P_SimTimeStep = 100\n"
    "model Ball : ThermalNetwork\n"
    "  node B capacitance 1e6 temperature 250\n"
    "  earth B sphere 0.1 emissivity 0.9 absorptivity 0.2\n"
    "  earth B area 0.5 view 0.25\n"
    "  Thermal_P_SimTimeStep = 100\n"
    "task Main\n"
    "  Plate.Step\n"
    "  Ball.Step\n"
    "schedule Main period 100\n";

// The spacecraft at the orbit radius, θ from the Sun's direction in the X-Y plane.
void placeAt(ThermalRig& rig, double thetaDegrees) {
    const double theta = thetaDegrees * std::numbers::pi / 180.0;
    const std::string position = "[" + formatDouble(kOrbitRadius * std::cos(theta)) + "," +
                                 formatDouble(kOrbitRadius * std::sin(theta)) + ",0]";
    for (const char* net : {"Plate", "Ball"}) {
        rig.set(std::string(net) + ".Thermal_U_Position_J", position);
        rig.set(std::string(net) + ".Thermal_U_SunPosition_J", "[1.495978707e11,0,0]");
    }
}

double plateView() { return std::pow(kEarthRadius / kOrbitRadius, 2); }

}  // namespace

TEST(ThermalEarth, LoadsAreTheClosedForms) {
    ScratchFolder dir;
    ThermalRig rig(dir.write("e.leme", kScenario));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    const double f = plateView();
    EXPECT_NEAR(f, 0.8120, 1e-4);  // 700 km
    const double fSphere = 0.5 * (1.0 - std::sqrt(1.0 - f));
    EXPECT_NEAR(fSphere, 0.2832, 1e-4);
    const double sphereArea = 4.0 * std::numbers::pi * 0.01;
    double t = 0.0;
    for (const double theta : {0.0, 60.0, 120.0, 180.0}) {
        SCOPED_TRACE(theta);
        placeAt(rig, theta);
        t += 100.0;
        ASSERT_TRUE(rig.runTo(t));
        const double cosTheta = std::max(0.0, std::cos(theta * std::numbers::pi / 180.0));
        const double reflected = kAlbedo * kSolar * cosTheta;  // W/m² leaving the Earth, seen
        EXPECT_NEAR(rig.value("Plate.Thermal_Y_EarthInfraredPower"),
                    kEpsilon * kArea * f * kInfrared, 1e-12);
        EXPECT_NEAR(rig.value("Plate.Thermal_Y_AlbedoPower"), kAlpha * kArea * f * reflected,
                    1e-12);
        // The sphere with its own ε and α, plus a surface of fixed F at the network's (1, 1).
        EXPECT_NEAR(rig.value("Ball.Thermal_Y_EarthInfraredPower"),
                    0.9 * sphereArea * fSphere * kInfrared + 0.5 * 0.25 * kInfrared, 1e-12);
        EXPECT_NEAR(rig.value("Ball.Thermal_Y_AlbedoPower"),
                    0.2 * sphereArea * fSphere * reflected + 0.5 * 0.25 * reflected, 1e-12);
    }
    EXPECT_EQ(rig.value("Plate.Thermal_Y_AlbedoPower"), 0.0);  // the night side
    // No position (unlinked, at the Earth's centre): no Earth.
    rig.set("Plate.Thermal_U_Position_J", "[0,0,0]");
    ASSERT_TRUE(rig.runTo(t + 100.0));
    EXPECT_EQ(rig.value("Plate.Thermal_Y_EarthInfraredPower"), 0.0);
    EXPECT_EQ(rig.value("Plate.Thermal_Y_AlbedoPower"), 0.0);
}

// The plate settles where it radiates what it absorbs: over the night side on the infrared
// alone, T⁴ = F·q_IR/σ + 3⁴ (241.3 K, whatever its ε), and over the sub-solar point with the
// albedo too. Within 1e-3 K after 50 time constants C/(4εσA T³); and what went in is what was
// stored and radiated, to 1e-6 relative.
TEST(ThermalEarth, APlateSettlesAtTheEquilibriumOfTheEarthsLoads) {
    ScratchFolder dir;
    for (const double theta : {180.0, 0.0}) {
        SCOPED_TRACE(theta);
        ThermalRig rig(dir.write("e.leme", kScenario));
        ASSERT_TRUE(rig.ok()) << rig.firstError();
        placeAt(rig, theta);
        ASSERT_TRUE(rig.runTo(40000));
        const double absorbed =
            plateView() * (kInfrared + (theta == 0.0 ? kAlpha / kEpsilon * kAlbedo * kSolar : 0.0));
        const double expected = std::pow(absorbed / kStefanBoltzmann + std::pow(3.0, 4), 0.25);
        if (theta == 180.0) {
            EXPECT_NEAR(expected, 241.3, 0.1);
        }
        EXPECT_NEAR(rig.value("Plate.Thermal_Y_Temperature"), expected, 1e-3);
        const double in = rig.value("Plate.Thermal_Y_EnergyIn");
        EXPECT_NEAR(
            in,
            rig.value("Plate.Thermal_Y_EnergyStored") + rig.value("Plate.Thermal_Y_EnergyRadiated"),
            1e-6 * in);
    }
}

}  // namespace leme
