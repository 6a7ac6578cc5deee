// The thermal network against closed forms: the tank's radiative equilibrium in sunlight and its
// cooling in shadow (thesis Table 6.10), a conducting chain's linear profile and a semi-infinite
// body's erfc transient, and the energy balance over an orbit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "models/thermal/thermal_network.h"
#include "tests/models/thermal/thermal_rig.h"

namespace leme {

namespace {

using models::thermal::kStefanBoltzmann;
using testing::repositoryPath;
using testing::ScratchFolder;
using testing::ThermalRig;

constexpr double kPi = std::numbers::pi;
constexpr double kAu = 1.495978707e11;
// The tank of Table 6.10.
constexpr double kRadius = 0.1;
constexpr double kCapacity = 8304.0 * 800.0 * 4.0 / 3.0 * kPi * kRadius * kRadius * kRadius;
constexpr double kArea = 4.0 * kPi * kRadius * kRadius;
constexpr double kSpace = 3.0;

// Radiative equilibrium of a lit sphere: ε·σ·4πr²·(T⁴ − 3⁴) = α·πr²·S  =>
// T⁴ = α·S/(4·ε·σ) + 3⁴. The T⁴ = α·S/(4·ε·σ) is 6.5e-7 K lower at 315 K.
double sunlitEquilibrium(double alpha, double epsilon, double irradiance) {
    return std::pow(alpha * irradiance / (4.0 * epsilon * kStefanBoltzmann) + std::pow(kSpace, 4),
                    0.25);
}

// C·dT/dt = −ε·σ·A·(T⁴ − a⁴), a = 3 K. With k = ε·σ·A/C,
//   t(T) = (1/k) ∫_T^T0 dx/(x⁴ − a⁴) = (1/(4·k·a³))·[ln((T0−a)(T+a)/((T0+a)(T−a)))
//                                                  − 2·(atan(T0/a) − atan(T/a))],
// which for a ≪ T is the series (1/k)·Σ_m a^(4m)/(4m+3)·(T^−(4m+3) − T0^−(4m+3)); its first
// term is the pure T⁴ law T(t) = (T0⁻³ + 3·k·t)^(−1/3). Three terms are exact to 1e-24 here.
double coolingTime(double t, double t0, double k) {
    double sum = 0.0;
    for (int m = 0; m < 3; ++m) {
        const double p = 4.0 * m + 3.0;
        sum += std::pow(kSpace, 4.0 * m) / p * (std::pow(t, -p) - std::pow(t0, -p));
    }
    return sum / k;
}
double coolingTemperature(double time, double t0, double k) {
    double t = std::pow(std::pow(t0, -3.0) + 3.0 * k * time, -1.0 / 3.0);  // the pure T⁴ law
    for (int i = 0; i < 20; ++i) {  // Newton on t(T) = time; dt/dT = −1/(k(T⁴ − a⁴))
        const double slope = -1.0 / (k * (std::pow(t, 4) - std::pow(kSpace, 4)));
        t -= (coolingTime(t, t0, k) - time) / slope;
    }
    return t;
}

}  // namespace

// Alone, tank.leme sits at 1 AU in full sunlight: from 273.15 K it reaches the equilibrium,
// with a time constant C/(4εσA·T³) ≈ 52 000 s; after 600 000 s it is within 4e-4 K of it.
TEST(ThermalClosedForms, TankInPermanentSunlightReachesRadiativeEquilibrium) {
    ThermalRig rig(repositoryPath("scenarios/thermal/tank.leme"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    rig.set("Tank.Thermal_P_Emissivity", "0.6");
    rig.set("@TankStep", "100");  // the step and the task's period together
    ASSERT_TRUE(rig.runTo(600'000));
    const double expected = sunlitEquilibrium(0.98, 0.6, 1370.0);
    EXPECT_NEAR(expected, 315.16, 0.01);  // the issue's ≈ 315 K
    EXPECT_NEAR(rig.value("Tank.Thermal_Y_Temperature"), expected, 0.1);
    EXPECT_NEAR(rig.value("Tank.Thermal_Y_Temperature"), expected, 1e-3);
    EXPECT_EQ(rig.value("Tank.Thermal_Y_Interval"), 100.0);
}

// In the orbit, with the eclipse forced false (lit everywhere downstream), the tank started at
// the equilibrium of its Sun distance stays there within 0.1 K over an orbit: the shadow and the
// (1 AU / d)² scaling reach it through the links.
TEST(ThermalClosedForms, ForcedSunlightInOrbitHoldsTheEquilibriumAtTheSunDistance) {
    ThermalRig rig(repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    rig.force("Eclipse.Eclipse_Y_Status", "false");
    rig.set("Tank.Thermal_P_Emissivity", "0.6");
    const auto& sim = *rig.sim;
    auto distance = [&] {
        const Field* sun = sim.findField("Sun.Sun_Y_Position_J");
        const Field* sc = sim.findField("SCDynamics.SCDyn_Y_Position_J");
        double d2 = 0.0;
        for (std::size_t i = 0; i < 3; ++i) {
            const double d = sun->elementAsDouble(i) - sc->elementAsDouble(i);
            d2 += d * d;
        }
        return std::sqrt(d2);
    };
    const double start = sunlitEquilibrium(0.98, 0.6, 1370.0 * std::pow(kAu / distance(), 2));
    rig.set("Tank.Thermal_Y_Temperature", formatDouble(start));
    double worst = 0.0;
    rig.observe([&](double) {
        const double s = 1370.0 * std::pow(kAu / distance(), 2);
        worst = std::max(worst, std::abs(rig.value("Tank.Thermal_Y_Temperature") -
                                         sunlitEquilibrium(0.98, 0.6, s)));
        EXPECT_EQ(rig.value("Tank.Thermal_U_ShadowFraction"), 0.0);
    });
    ASSERT_TRUE(rig.runTo(5927));
    EXPECT_LT(worst, 0.1);
    EXPECT_GT(start, 315.5);  // March: the Earth is nearer than 1 AU
}

// In permanent shadow (the eclipse forced true) the tank cools as the closed form of
// C·dT/dt = −ε·σ·A·(T⁴ − 3⁴), checked at every 10 s output over an orbit to 1e-4 K (CVODE's
// tolerances are 1e-6 relative and 1e-6 K); the pure T⁴
// law differs from it by at most k·3⁴·t (under 1e-7 K here).
TEST(ThermalClosedForms, TankInPermanentShadowCoolsAsTheClosedForm) {
    ThermalRig rig(repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    rig.force("Eclipse.Eclipse_Y_Status", "true");
    const double epsilon = 0.7, t0 = 273.15;
    const double k = epsilon * kStefanBoltzmann * kArea / kCapacity;
    double worst = 0.0, worstPure = 0.0, last = 0.0;
    rig.observe([&](double t) {
        if (std::fmod(t, 10.0) != 0.0) return;  // the tank's outputs, every 10 s
        const double model = rig.value("Tank.Thermal_Y_Temperature");
        const double exact = coolingTemperature(t, t0, k);
        const double pure = std::pow(std::pow(t0, -3.0) + 3.0 * k * t, -1.0 / 3.0);
        worst = std::max(worst, std::abs(model - exact));
        worstPure = std::max(worstPure, std::abs(pure - exact) - k * std::pow(kSpace, 4) * t);
        last = t;
    });
    ASSERT_TRUE(rig.runTo(5930));
    EXPECT_EQ(last, 5930.0);
    EXPECT_LT(worst, 1e-4);
    EXPECT_LE(worstPure, 1e-9);  // |pure − exact| ≤ k·a⁴·t, to round-off
    EXPECT_NEAR(rig.value("Tank.Thermal_Y_Temperature"), 267.5, 0.05);  // 5.7 K in an orbit
    EXPECT_EQ(rig.value("Tank.Thermal_Y_SolarPower"), 0.0);
}

// A chain between two fixed temperatures: at steady state the linear profile. Nodes sit at
// x = (k − ½)·dx, the ends a half node from the boundaries (G = k·A/(dx/2)), so the discrete
// steady state is exactly T(x) = T_hot + (T_cold − T_hot)·x/L.
TEST(ThermalClosedForms, ChainWithBothEndsFixedReachesTheLinearProfile) {
    ScratchFolder dir;
    ThermalRig rig(dir.write("rod.leme",
                             "model Rod : ThermalNetwork\n"
                             "  boundary Hot 400\n"
                             "  boundary Cold 300\n"
                             "  chain T 20 length 1 area 1 conductivity 1 density 1 cp 1 "
                             "temperature 300\n"
                             "  conductor Hot T.1 conductivity 1 area 1 length 0.025\n"
                             "  conductor T.20 Cold conductivity 1 area 1 length 0.025\n"
                             "  Thermal_P_SimTimeStep = 1\n"
                             "task Main\n  Rod.Step\nschedule Main period 1\n"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    ASSERT_TRUE(rig.runTo(20));  // 200 time constants L²/(π²α) = 0.1 s
    for (std::size_t k = 0; k < 20; ++k) {
        const double x = (static_cast<double>(k) + 0.5) * 0.05;
        EXPECT_NEAR(rig.value("Rod.Thermal_Y_Temperature", k), 400.0 - 100.0 * x, 1e-5) << k;
        EXPECT_NEAR(rig.value("Rod.Thermal_Y_NodeFlow", k), 0.0, 1e-4) << k;
    }
    // 100 W flows through; what the hot end gives the cold end takes.
    EXPECT_NEAR(rig.value("Rod.Thermal_Y_ConductedPower"), 0.0, 1e-4);
    EXPECT_NEAR(rig.value("Rod.Thermal_Y_EnergyStored"),
                -rig.value("Rod.Thermal_Y_EnergyConducted"), 1e-6);
}

// A long chain whose face is held at T1 from t = 0 behaves as a semi-infinite body:
// T(x, t) = T1 + (T0 − T1)·erf(x / (2√(αt))). With dx = 2 mm and √(αt) = 0.1 m the
// second-order spatial error is (dx/2√(αt))² of ΔT, about 1e-4·100 K: the bound is 0.02 K.
TEST(ThermalClosedForms, SemiInfiniteTransientMatchesErfc) {
    ScratchFolder dir;
    ThermalRig rig(dir.write("slab.leme",
                             "model Slab : ThermalNetwork\n"
                             "  boundary Face 400\n"
                             "  chain X 500 length 1 area 1 conductivity 1 density 1e4 cp 1 "
                             "temperature 300\n"
                             "  conductor Face X.1 conductivity 1 area 1 length 0.001\n"
                             "  Thermal_P_SimTimeStep = 10\n"
                             "task Main\n  Slab.Step\nschedule Main period 10\n"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    ASSERT_TRUE(rig.runTo(100));
    const double alpha = 1.0 / 1e4, t = 100.0, dx = 0.002;
    double worst = 0.0;
    for (std::size_t k = 0; k < 200; ++k) {  // to x = 0.4 m, four diffusion lengths
        const double x = (static_cast<double>(k) + 0.5) * dx;
        const double exact = 400.0 - 100.0 * std::erf(x / (2.0 * std::sqrt(alpha * t)));
        worst = std::max(worst, std::abs(rig.value("Slab.Thermal_Y_Temperature", k) - exact));
    }
    EXPECT_LT(worst, 0.02);
    // The heat in is the surface flux's integral, 2·k·ΔT·√(t/(πα)) per m² = 112 838 J, to
    // the same (dx/2√(αt))² = 1e-4.
    const double heat = 2.0 * 100.0 * std::sqrt(t / (kPi * alpha));
    EXPECT_NEAR(rig.value("Slab.Thermal_Y_EnergyStored"), heat, 1e-4 * heat);
}

// Energy in = stored + radiated (+ conducted) over an orbit, to 1e-6 relative, for the tank in
// its orbit and for the bar under its heater, with the steps changed midway.
TEST(ThermalClosedForms, EnergyBalanceOverAnOrbit) {
    ThermalRig rig(repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    ASSERT_TRUE(rig.runTo(1000));
    rig.set("@BarStep", "1");
    ASSERT_TRUE(rig.runTo(1500));
    rig.set("@BarStep", "10");
    rig.set("@TankStep", "30");
    rig.set("Tank.Thermal_P_Emissivity", "0.6");
    ASSERT_TRUE(rig.runTo(5927));
    for (const std::string net : {"Tank", "Bar"}) {
        const double in = rig.value(net + ".Thermal_Y_EnergyIn");
        const double out = rig.value(net + ".Thermal_Y_EnergyStored") +
                           rig.value(net + ".Thermal_Y_EnergyRadiated") +
                           rig.value(net + ".Thermal_Y_EnergyConducted");
        EXPECT_GT(in, 0.0) << net;
        EXPECT_LT(std::abs(in - out) / in, 1e-6) << net << ": in " << in << ", out " << out;
        EXPECT_GT(rig.value(net + ".Thermal_Y_SolverSteps"), 0) << net;
        EXPECT_GT(rig.value(net + ".Thermal_Y_JacobianEvaluations"), 0) << net;
    }
    // The tank's sunlight over the orbit's lit part: α·πr²·S·(AU/d)² for about 3880 s.
    EXPECT_NEAR(rig.value("Tank.Thermal_Y_EnergyIn") / (0.98 * kPi * 0.01 * 1370.0 * 1.0085),
                3880.0, 15.0);
    // The bar's: its heater's 20 W times the time it was on.
    EXPECT_EQ(std::fmod(rig.value("Bar.Thermal_Y_EnergyIn"), 20.0), 0.0);
}

}  // namespace leme
