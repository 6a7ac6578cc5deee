// The heated bar of thesis 6.12.1.1 under the law of Fig 6.54 (HeaterController), in our reading
// of Table 6.9 (docs/thermal.md): degrees Celsius throughout, Fig 6.54's node names exchanged
// (STS1, 355/360 °C, on T.25; STS2, 310.15/315.15 °C, on T.150), the bar starting at 325 °C.
// Checked against what 6.12.2 tells: the heater off until the starting heat has gone (first on at
// t = 1000 s), on until T.25 is "close to 360 degrees" (paused around 1057 s after it switched
// off), then switching every ten seconds or so (Fig 6.56), the thermistors within their limits,
// T.250 near its set point (280-300 °C, "close to 290 °C at t = 3044s") and more switching at a
// 1 s task period than at 10 s (the thesis's point).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "tests/models/thermal/thermal_rig.h"

namespace leme {

namespace {

using testing::repositoryPath;
using testing::ScratchFolder;
using testing::ThermalRig;

// Table 6.9.
constexpr double kConductivity = 15.0;
constexpr double kSection = 0.005 * 0.05;
constexpr double kDiffusivity = kConductivity / (8304.0 * 800.0);
constexpr double kPower = 20.0;
constexpr double kNodeLength = 0.1 / 500.0;
// Fig 6.54's thresholds, °C as kelvin: STS1 on T.25, STS2 on T.150, the inhibit on T.1.
constexpr double kCelsius = 273.15;
constexpr double kSts1Upper = 360.0 + kCelsius, kSts1Lower = 355.0 + kCelsius;
constexpr double kSts2Upper = 315.15 + kCelsius, kSts2Lower = 310.15 + kCelsius;
constexpr double kInhibit = 385.0 + kCelsius;
constexpr double kTargetLow = 280.0 + kCelsius, kTargetHigh = 300.0 + kCelsius;

// The most one more task period τ of full heating can add anywhere in the bar: the rise of the
// heated face of a semi-infinite bar under P for τ, 2·P/(k·A)·√(ατ/π) (a pulse's response is
// largest at the face, at the pulse's end). 9.0 K for 1 s, 28.6 K for 10 s.
double onePeriodOvershoot(double tau) {
    return 2.0 * kPower / (kConductivity * kSection) *
           std::sqrt(kDiffusivity * tau / std::numbers::pi);
}

// The time a semi-infinite bar at a uniform temperature, heated on its face by P from t = 0,
// takes to rise by `rise` at depth x: ΔT(x, t) = (2q/k)·√(αt)·ierfc(x / (2√(αt))), q = P/A,
// ierfc(u) = exp(−u²)/√π − u·erfc(u) (Carslaw and Jaeger, 2.9). ΔT grows with t: bisection.
double semiInfiniteRiseTime(double x, double rise) {
    auto deltaT = [x](double t) {
        const double root = std::sqrt(kDiffusivity * t);
        const double u = x / (2.0 * root);
        const double ierfc = std::exp(-u * u) / std::sqrt(std::numbers::pi) - u * std::erfc(u);
        return 2.0 * kPower / (kSection * kConductivity) * root * ierfc;
    };
    double lo = 0.0, hi = 1e4;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (deltaT(mid) < rise ? lo : hi) = mid;
    }
    return lo;
}

struct BarRun {
    std::vector<double> switchTimes;  // changes of Heater_Y_On
    double t25AtFirstOn = 0.0;
    double maxT25 = 0.0, maxT150 = 0.0, minT150 = 1e9, maxT1 = 0.0;  // from the first switch-on
    double t250At3044 = 0.0;
    std::vector<double> t250, t250Late, t150Late, radiatedLate;  // every 500 s; the last 1000 s
};

// The bar alone from 0 to `until`, its task at `period` from the first switch-on on (the
// thesis's act at its first breakpoint).
BarRun runBar(double period, double until) {
    ThermalRig rig(repositoryPath("scenarios/thermal/bar.leme"));
    EXPECT_TRUE(rig.ok()) << rig.firstError();
    BarRun out;
    if (!rig.ok()) return out;
    bool on = false;
    rig.observe([&](double t) {
        const bool now = rig.value("Heater.Heater_Y_On") != 0.0;
        const double t25 = rig.value("Bar.Thermal_Y_Temperature", 24);
        const double t150 = rig.value("Bar.Thermal_Y_Temperature", 149);
        if (now != on) {
            if (out.switchTimes.empty()) out.t25AtFirstOn = t25;
            out.switchTimes.push_back(t);
        }
        on = now;
        if (!out.switchTimes.empty()) {
            out.maxT25 = std::max(out.maxT25, t25);
            out.maxT150 = std::max(out.maxT150, t150);
            out.minT150 = std::min(out.minT150, t150);
            out.maxT1 = std::max(out.maxT1, rig.value("Bar.Thermal_Y_Temperature", 0));
        }
        if (std::fmod(t, 500.0) == 0.0)
            out.t250.push_back(rig.value("Bar.Thermal_Y_Temperature", 249));
        if (std::abs(t - 3044.0) < 0.5 * period)
            out.t250At3044 = rig.value("Bar.Thermal_Y_Temperature", 249);
        if (t > until - 1000.0) {
            out.t150Late.push_back(t150);
            out.t250Late.push_back(rig.value("Bar.Thermal_Y_Temperature", 249));
            out.radiatedLate.push_back(rig.value("Bar.Thermal_Y_RadiatedPower"));
        }
    });
    EXPECT_TRUE(rig.runTo(std::min(until, 1010.0)));
    EXPECT_EQ(out.switchTimes.size(), until < 1010.0 ? 0u : 1u);  // on at 1010 s, not before
    if (period != 10.0) rig.set("@BarStep", formatDouble(period));
    EXPECT_TRUE(rig.runTo(until));
    EXPECT_EQ(rig.value("Heater.Heater_Y_Switches"), static_cast<double>(out.switchTimes.size()));
    EXPECT_EQ(rig.value("Bar.Thermal_Y_Interval"), period);
    return out;
}

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

// Thesis 6.12.2: "due to its initial temperature ... the heater in the bar model remains off,
// until the extra heat slowly dissipates out", and "is turned on for the first time at the
// simulation clock t = 1000s". The bar at 325 °C holds STS2 open until T.150 falls below
// 310.15 °C: at 1010 s (the start was chosen for it: 324.8 °C gives 1000 s). Then the heater
// stays on until T.25, 4.9 mm from it, is "close to 360 degrees": the time a semi-infinite bar
// takes to rise from T.25's temperature at the switch-on to 360 °C there (58 s), within 10 %;
// the thesis paused "around t = 1057" after that switch-off, 57 s on. At 1 s the heater then
// switches every ten seconds or so: Fig 6.56 shows it off for 12 s (1083-1095), on for 10 s
// (1095-1105), off for 17 s (1105-1122); our next two stretches lie in [8, 20] s. Then ours
// stops: T.150 has passed 315.15 °C and its latch holds the heater off for over 100 s (the
// thesis's heater goes on switching; docs/thermal.md).
TEST(ThermalBar, TheHeaterWaitsForTheStartingHeatToGoThenSwitchesAsFig656) {
    const BarRun run = runBar(1.0, 1200.0);
    ASSERT_EQ(run.switchTimes.size(), 4u);
    EXPECT_EQ(run.switchTimes[0], 1010.0);
    const double expected = semiInfiniteRiseTime(24.5 * kNodeLength, kSts1Upper - run.t25AtFirstOn);
    EXPECT_NEAR(expected, 58.0, 0.5);
    const double firstOn = run.switchTimes[1] - run.switchTimes[0];
    EXPECT_NEAR(firstOn, expected, 0.1 * expected);
    EXPECT_NEAR(firstOn, 1057.0 - 1000.0, 6.0);  // the thesis's, within 10 %
    for (std::size_t i = 2; i < 4; ++i) {
        const double stretch = run.switchTimes[i] - run.switchTimes[i - 1];
        EXPECT_GE(stretch, 8.0) << i;
        EXPECT_LE(stretch, 20.0) << i;
    }
    EXPECT_LT(run.switchTimes[3], 1200.0 - 100.0);
}

// Fig 6.57: "the control nodes T.25 and T.150 are kept within the limits". From the first
// switch-on, at 1 s and at 10 s: T.25 never above 360 °C but for one period's lateness, the
// heated-face rise of one more period τ of full power (onePeriodOvershoot: 9.0 K at 1 s, 28.6 K
// at 10 s; seen 1.5 and 6.1 K); T.1 never above the inhibit's 385 °C but for the same; T.150,
// 30 mm from the heater, in its band but for the heat on its way to it when its latch opens
// (seen 4.3 K above at 1 s, 5.7 K at 10 s: the last pulse's 200 J over the 50 J/K between it and
// the heater is 4 K; allowed 8 K) and for the wait while T.25's latch is open (seen 0.8 and
// 1.0 K below; allowed 2 K); and T.150 under T.25's band, T.25 under the inhibit's.
TEST(ThermalBar, ThermistorsStayWithinTheirLimits) {
    for (const double period : {1.0, 10.0}) {
        SCOPED_TRACE(period);
        const BarRun run = runBar(period, 3100.0);
        EXPECT_LE(run.maxT25, kSts1Upper + onePeriodOvershoot(period));
        EXPECT_GT(run.maxT25, kSts1Upper);  // the band is reached and left: it is the band at work
        EXPECT_LE(run.maxT1, kInhibit + onePeriodOvershoot(period));
        EXPECT_GT(run.maxT150, kSts2Upper);
        EXPECT_LT(run.maxT150, kSts2Upper + 8.0);
        EXPECT_GT(run.minT150, kSts2Lower - 2.0);
        EXPECT_LT(run.maxT150, kSts1Lower);
        EXPECT_LT(run.maxT25, kInhibit);
    }
    EXPECT_NEAR(onePeriodOvershoot(10.0), 28.6, 0.1);
}

// The thesis's point: at 1 s the heater switches several times where at 10 s it switches fewer
// (each 10 s pulse puts 200 J in and takes longer to spread below the band). Same span, from
// the first switch-on to 3100 s.
TEST(ThermalBar, AtOneSecondTheHeaterSwitchesMoreOftenThanAtTen) {
    const BarRun fine = runBar(1.0, 3100.0);
    const BarRun coarse = runBar(10.0, 3100.0);
    EXPECT_GT(fine.switchTimes.size(), coarse.switchTimes.size());
    EXPECT_GE(fine.switchTimes.size(), 20u);
}

// T.250, the middle, sits in its 280-300 °C band: at 3044 s "close to 290 °C" (thesis), and it
// settles toward the steady state the law implies: T.150 held in its band, the insulated bar
// between them carrying what the exposed fifth radiates, so T.250 → T̄.150 − P_rad·Δx/(k·A),
// Δx = 100 nodes = 20 mm (≈ 296 °C): the mean of the last 1000 s (two bursts) within 1 K of it.
// It comes down from the start's 325 °C, into the band by 2000 s, and stays there.
TEST(ThermalBar, TargetNodeSettlesInItsBand) {
    const BarRun run = runBar(10.0, 6000.0);
    ASSERT_EQ(run.t250.size(), 13u);
    const double target =
        mean(run.t150Late) - mean(run.radiatedLate) * 0.020 / (kConductivity * kSection);
    EXPECT_GT(target, kTargetLow);
    EXPECT_LT(target, kTargetHigh);
    EXPECT_NEAR(run.t250At3044, 290.0 + kCelsius, 10.0);
    EXPECT_GT(run.t250At3044, kTargetLow);
    EXPECT_LT(run.t250At3044, kTargetHigh);
    for (std::size_t i = 4; i < run.t250.size(); ++i) {
        EXPECT_GT(run.t250[i], kTargetLow) << i;
        EXPECT_LT(run.t250[i], kTargetHigh) << i;
    }
    EXPECT_GT(run.t250[0], kTargetHigh);  // 325 °C at the start
    EXPECT_NEAR(mean(run.t250Late), target, 1.0);
}

// With the heater's power forced (20 W for 60 s, then none), the bar's temperatures do not depend
// on the task period beyond the solver's tolerance: 1 s and 10 s agree to 2e-3 K at 300 s.
TEST(ThermalBar, ResultsDoNotDependOnTheTaskPeriod) {
    std::vector<double> results[2];
    for (int i = 0; i < 2; ++i) {
        ThermalRig rig(repositoryPath("scenarios/thermal/bar.leme"));
        ASSERT_TRUE(rig.ok()) << rig.firstError();
        if (i == 0) rig.set("@BarStep", "1");
        // The power the bar reads: the value it pulls at t holds over the interval ending at
        // t, so 20 W over [0, 60] at either period.
        rig.force("Heater.Heater_Y_Power", "20");
        ASSERT_TRUE(rig.runTo(60));
        rig.force("Heater.Heater_Y_Power", "0");
        ASSERT_TRUE(rig.runTo(300));
        for (std::size_t k = 0; k < 500; ++k)
            results[i].push_back(rig.value("Bar.Thermal_Y_Temperature", k));
        EXPECT_EQ(rig.value("Bar.Thermal_Y_EnergyIn"), 20.0 * 60.0);
    }
    double worst = 0.0;
    for (std::size_t k = 0; k < 500; ++k)
        worst = std::max(worst, std::abs(results[0][k] - results[1][k]));
    EXPECT_LT(worst, 2e-3);
    EXPECT_GT(results[0][0], 300.0);
}

// Fig 6.54 on its own, with its defaults (its thresholds, °C as kelvin): the latches'
// hysteresis, the inhibit, the power, forcing.
TEST(ThermalBar, HeaterLawOfFig654) {
    ScratchFolder dir;
    ThermalRig rig(dir.write("h.leme",
                             "model H : HeaterController\n"
                             "task Main\n  H.Step\nschedule Main period 1\n"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    auto at = [&](double t, double s1, double s2, double t1) {  // °C
        rig.set("H.Heater_U_Sensor1", formatDouble(s1 + kCelsius));
        rig.set("H.Heater_U_Sensor2", formatDouble(s2 + kCelsius));
        rig.set("H.Heater_U_InhibitTemperature", formatDouble(t1 + kCelsius));
        EXPECT_TRUE(rig.runTo(t));
        return rig.value("H.Heater_Y_On") != 0.0;
    };
    EXPECT_EQ(rig.value("H.Heater_P_Sensor1Upper"), kSts1Upper);
    EXPECT_EQ(rig.value("H.Heater_P_Sensor2Lower"), kSts2Lower);
    EXPECT_EQ(rig.value("H.Heater_P_InhibitLimit"), kInhibit);
    EXPECT_TRUE(at(0, 300, 300, 300));  // both latches start closed
    EXPECT_EQ(rig.value("H.Heater_Y_Power"), 20.0);
    EXPECT_FALSE(at(1, 300, 316, 300));  // sensor 2 above 315.15: STS2 opens
    EXPECT_FALSE(at(2, 300, 312, 300));  // inside the band: it holds
    EXPECT_TRUE(at(3, 300, 310, 300));   // below 310.15: closes
    EXPECT_FALSE(at(4, 361, 312, 300));  // sensor 1 above 360: STS1 opens
    EXPECT_FALSE(at(5, 357, 312, 300));
    EXPECT_TRUE(at(6, 354, 312, 300));
    EXPECT_FALSE(at(7, 354, 312, 386));  // T.1 above 385: inhibited, off
    EXPECT_EQ(rig.value("H.Heater_Y_Inhibited"), 1.0);
    EXPECT_TRUE(at(8, 354, 312, 380));
    EXPECT_EQ(rig.value("H.Heater_Y_Switches"), 7.0);  // off->on at 0, then six changes
    // Thresholds are steerable; a forced On is what the power follows.
    rig.set("H.Heater_P_Sensor2Upper", formatDouble(311 + kCelsius));
    EXPECT_FALSE(at(9, 354, 312, 300));
    rig.force("H.Heater_Y_On", "true");
    EXPECT_TRUE(rig.runTo(10));
    EXPECT_EQ(rig.value("H.Heater_Y_Power"), 20.0);
    rig.set("H.Heater_P_Sensor2Lower", formatDouble(320 + kCelsius));  // above the upper: refused
    EXPECT_FALSE(rig.sim->run(secondsToNanoseconds(11.0)));
}

// A forced thermistor node is what the heater reads (the link carries the forced value) and
// what the bar's own flows are computed from. At t = 0 the bar's 325 °C holds STS2 open; T.150
// forced to 500 K closes it and the heater comes on.
TEST(ThermalBar, AForcedNodeIsWhatEveryReaderSees) {
    ThermalRig rig(repositoryPath("scenarios/thermal/bar.leme"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    ASSERT_TRUE(rig.runTo(0));
    EXPECT_EQ(rig.value("Heater.Heater_Y_On"), 0.0);
    EXPECT_EQ(rig.value("Heater.Heater_Y_Sts2"), 0.0);
    rig.force("Bar.Thermal_Y_Temperature[149]", "500");
    ASSERT_TRUE(rig.runTo(10));
    EXPECT_EQ(rig.value("Heater.Heater_U_Sensor2"), 500.0);
    EXPECT_EQ(rig.value("Heater.Heater_Y_Sts2"), 1.0);
    EXPECT_EQ(rig.value("Heater.Heater_Y_On"), 1.0);
    // Node 150 at 500 K next to nodes near 598 K: 2 × 18.75 W/K × ~98 K into it.
    EXPECT_GT(rig.value("Bar.Thermal_Y_NodeFlow", 149), 3000.0);
    EXPECT_LT(rig.value("Bar.Thermal_Y_NodeFlow", 148), -1000.0);
    // The model's own value goes on (Fig 5.9): unforced, the heater sees it again.
    const Field* t = rig.sim->findField("Bar.Thermal_Y_Temperature");
    double actual = 0.0;
    std::memcpy(&actual, t->actualElement(149), sizeof actual);
    EXPECT_GT(actual, 590.0);
}

}  // namespace leme
