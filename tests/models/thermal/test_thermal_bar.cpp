// The heated bar of thesis 6.12.1.1 under the law of Fig 6.54 (HeaterController), in the kelvin
// reading of Table 6.9 (docs/thermal.md): the thermistors within their bands, the target node
// converging, and more switching at a 1 s task period than at 10 s (the thesis's point).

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
// Fig 6.54's bands, kelvin.
constexpr double kSts1Upper = 360.0, kSts2Upper = 315.15, kSts2Lower = 310.15;
constexpr double kInhibit = 385.0;

// The most one more task period τ of full heating can add anywhere in the bar: the rise of the
// heated face of a semi-infinite bar under P for τ, 2·P/(k·A)·√(ατ/π) (a pulse's response is
// largest at the face, at the pulse's end). 9.0 K for 1 s, 28.6 K for 10 s.
double onePeriodOvershoot(double tau) {
    return 2.0 * kPower / (kConductivity * kSection) *
           std::sqrt(kDiffusivity * tau / std::numbers::pi);
}

struct BarRun {
    double firstOff = -1.0;
    double maxT25 = 0.0, minT25 = 1e9, maxT150 = 0.0, maxT1 = 0.0;
    int switches = 0;                           // changes of Heater_Y_On
    std::vector<double> t250;                   // every 500 s from 0
    std::vector<double> t25Late, radiatedLate;  // the last 1000 s
};

BarRun runBar(double period, double until) {
    ThermalRig rig(repositoryPath("scenarios/thermal/bar.leme"));
    EXPECT_TRUE(rig.ok()) << rig.firstError();
    BarRun out;
    if (!rig.ok()) return out;
    if (period != 10.0) rig.set("@BarStep", formatDouble(period));
    bool on = false;
    rig.observe([&](double t) {
        const bool now = rig.value("Heater.Heater_Y_On") != 0.0;
        if (now != on) ++out.switches;
        if (on && !now && out.firstOff < 0) out.firstOff = t;
        on = now;
        const double t25 = rig.value("Bar.Thermal_Y_Temperature", 24);
        if (out.firstOff >= 0) {  // T.25 has reached its band once
            out.maxT25 = std::max(out.maxT25, t25);
            out.minT25 = std::min(out.minT25, t25);
        }
        out.maxT150 = std::max(out.maxT150, rig.value("Bar.Thermal_Y_Temperature", 149));
        out.maxT1 = std::max(out.maxT1, rig.value("Bar.Thermal_Y_Temperature", 0));
        if (std::fmod(t, 500.0) == 0.0)
            out.t250.push_back(rig.value("Bar.Thermal_Y_Temperature", 249));
        if (t > until - 1000.0) {
            out.t25Late.push_back(t25);
            out.radiatedLate.push_back(rig.value("Bar.Thermal_Y_RadiatedPower"));
        }
    });
    EXPECT_TRUE(rig.runTo(until));
    EXPECT_EQ(rig.value("Heater.Heater_Y_Switches"), out.switches);
    EXPECT_EQ(rig.value("Bar.Thermal_Y_Interval"), period);
    return out;
}

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

// Bar at 293.15 K, heater law from t = 0: T.25, 4.8 mm from the heater, holds the duty. From its
// first switch-off on, T.25 stays in [310.15, 315.15] K but for one period's lateness: above by
// at most onePeriodOvershoot(τ) (seen: 2.8 K at 1 s, 5.7 K at 10 s, of which about 1.9 K is the
// heat already on its way when the heater stops), below by at most the fall of T.25 over one
// period (under 0.35 K/s near the band in the first 1500 s, while the cold bar draws the heat
// away fast: seen 0.17 K at 1 s, 0.76 K at 10 s). T.150, 30 mm away, stays
// below STS1's upper limit (STS1 never opens), and T.1 below the inhibit limit.
TEST(ThermalBar, ThermistorsStayWithinTheirBandsPlusOnePeriod) {
    for (const double period : {1.0, 10.0}) {
        SCOPED_TRACE(period);
        const BarRun run = runBar(period, 1500.0);
        EXPECT_GT(run.firstOff, 10.0);
        EXPECT_LT(run.firstOff, 60.0);
        EXPECT_LE(run.maxT25, kSts2Upper + onePeriodOvershoot(period));
        EXPECT_GE(run.minT25, kSts2Lower - 0.35 * period);
        EXPECT_GT(run.maxT25, kSts2Upper);  // the band is reached and left: it is the band at work
        EXPECT_LT(run.maxT150, kSts1Upper);
        EXPECT_LT(run.maxT1, kInhibit);
    }
    EXPECT_NEAR(onePeriodOvershoot(10.0), 28.6, 0.1);
}

// The thesis's point: at 1 s the heater switches several times where at 10 s it switches fewer
// (each 10 s pulse puts 200 J in and takes longer to spread below the band).
TEST(ThermalBar, AtOneSecondTheHeaterSwitchesMoreOftenThanAtTen) {
    const BarRun fine = runBar(1.0, 1500.0);
    const BarRun coarse = runBar(10.0, 1500.0);
    EXPECT_GT(fine.switches, coarse.switches);
    EXPECT_GE(fine.switches, 20);
}

// T.250, the middle, rises from 293.15 K toward the steady state the law implies: T.25 held at
// its band, the insulated bar between them carrying what the exposed fifth radiates, so
// T.250 → T̄.25 − P_rad·Δx/(k·A) with Δx = 225 nodes = 45 mm (≈ 308 K). The thesis's 280–300 is
// not reachable by this law in the kelvin reading (docs/thermal.md).
TEST(ThermalBar, TargetNodeConvergesTowardTheSteadyStateOfTheLaw) {
    const BarRun run = runBar(10.0, 6000.0);
    ASSERT_EQ(run.t250.size(), 13u);
    const double target =
        mean(run.t25Late) - mean(run.radiatedLate) * 0.045 / (kConductivity * kSection);
    EXPECT_NEAR(target, 308.0, 1.0);
    // It approaches from below; each 10 s pulse of the heater moves it by up to 0.2 K.
    for (std::size_t i = 1; i < run.t250.size(); ++i) {
        EXPECT_GT(run.t250[i], run.t250[i - 1] - 0.2) << i;
        EXPECT_LT(run.t250[i], target) << i;
    }
    EXPECT_GT(run.t250[6], run.t250[0] + 10.0);
    EXPECT_GT(run.t250[12], run.t250[6]);
    // The gap shrinks: by 5 at 6000 s, to under 1.5 K.
    EXPECT_LT(target - run.t250.back(), (target - run.t250.front()) / 5.0);
    EXPECT_LT(target - run.t250.back(), 1.5);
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

// Fig 6.54 on its own: the latches' hysteresis, the inhibit, the power, forcing.
TEST(ThermalBar, HeaterLawOfFig654) {
    ScratchFolder dir;
    ThermalRig rig(dir.write("h.leme",
                             "model H : HeaterController\n"
                             "task Main\n  H.Step\nschedule Main period 1\n"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    auto at = [&](double t, double s1, double s2, double t1) {
        rig.set("H.Heater_U_Sensor1", formatDouble(s1));
        rig.set("H.Heater_U_Sensor2", formatDouble(s2));
        rig.set("H.Heater_U_InhibitTemperature", formatDouble(t1));
        EXPECT_TRUE(rig.runTo(t));
        return rig.value("H.Heater_Y_On") != 0.0;
    };
    EXPECT_TRUE(at(0, 300, 300, 300));  // both latches start closed
    EXPECT_EQ(rig.value("H.Heater_Y_Power"), 20.0);
    EXPECT_FALSE(at(1, 300, 316, 300));  // T.25 above 315.15: STS2 opens
    EXPECT_FALSE(at(2, 300, 312, 300));  // inside the band: it holds
    EXPECT_TRUE(at(3, 300, 310, 300));   // below 310.15: closes
    EXPECT_FALSE(at(4, 361, 312, 300));  // T.150 above 360: STS1 opens
    EXPECT_FALSE(at(5, 357, 312, 300));
    EXPECT_TRUE(at(6, 354, 312, 300));
    EXPECT_FALSE(at(7, 354, 312, 386));  // T.1 above 385: inhibited, off
    EXPECT_EQ(rig.value("H.Heater_Y_Inhibited"), 1.0);
    EXPECT_TRUE(at(8, 354, 312, 380));
    EXPECT_EQ(rig.value("H.Heater_Y_Switches"), 7.0);  // off->on at 0, then six changes
    // Thresholds are steerable; a forced On is what the power follows.
    rig.set("H.Heater_P_Sensor2Upper", "311");
    EXPECT_FALSE(at(9, 354, 312, 300));
    rig.force("H.Heater_Y_On", "true");
    EXPECT_TRUE(rig.runTo(10));
    EXPECT_EQ(rig.value("H.Heater_Y_Power"), 20.0);
    rig.set("H.Heater_P_Sensor2Lower", "320");  // above the upper limit: refused at Step
    EXPECT_FALSE(rig.sim->run(secondsToNanoseconds(11.0)));
}

// A forced thermistor node is what the heater reads (the link carries the forced value) and
// what the bar's own flows are computed from.
TEST(ThermalBar, AForcedNodeIsWhatEveryReaderSees) {
    ThermalRig rig(repositoryPath("scenarios/thermal/bar.leme"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    ASSERT_TRUE(rig.runTo(0));
    EXPECT_EQ(rig.value("Heater.Heater_Y_On"), 1.0);
    rig.force("Bar.Thermal_Y_Temperature[24]", "400");
    ASSERT_TRUE(rig.runTo(10));
    EXPECT_EQ(rig.value("Heater.Heater_U_Sensor2"), 400.0);
    EXPECT_EQ(rig.value("Heater.Heater_Y_On"), 0.0);
    EXPECT_EQ(rig.value("Heater.Heater_Y_Sts2"), 0.0);
    // Node 25 at 400 K next to nodes near 300 K: 2 × 18.75 W/K × ~100 K out of it.
    EXPECT_LT(rig.value("Bar.Thermal_Y_NodeFlow", 24), -3000.0);
    EXPECT_GT(rig.value("Bar.Thermal_Y_NodeFlow", 23), 1000.0);
    // The model's own value goes on (Fig 5.9): unforced, the heater sees it again.
    const Field* t = rig.sim->findField("Bar.Thermal_Y_Temperature");
    double actual = 0.0;
    std::memcpy(&actual, t->actualElement(24), sizeof actual);
    EXPECT_LT(actual, 330.0);
}

}  // namespace leme
