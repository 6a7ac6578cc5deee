// scenarios/thermal in its orbit, and steered: the tank against the eclipse and its emissivity
// (thesis Figs 6.58, 6.59), the task period that the adapters change with the step (thesis Fig
// 6.52), journals and snapshots that give the same bits, the three linear solvers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "kernel/journal.h"
#include "kernel/snapshot_file.h"
#include "tests/models/thermal/thermal_rig.h"

namespace leme {

namespace {

using testing::repositoryPath;
using testing::ScratchFolder;
using testing::ThermalRig;

constexpr double kOrbit = 5926.9;  // s, the baseline's 700 km orbit

// scenarios/thermal with the bar parked (heater forced off, a step of 1000 s), for tank studies.
void parkTheBar(ThermalRig& rig) {
    rig.force("Heater.Heater_Y_On", "false");
    rig.set("@BarStep", "1000");
}

Nanoseconds periodOf(const Simulator& sim, const std::string& task) {
    for (const ScheduledEvent& e : sim.scheduler().pending()) {
        if (e.task->name == task) return e.period;
    }
    return -1;
}

// Every field's bytes and what readers see: equal means the same state.
std::string everything(const Simulator& sim) {
    std::string bytes = formatSeconds(sim.simulationTime());
    for (const Field* f : sim.fields()) {
        bytes.append(reinterpret_cast<const char*>(f->data()), f->byteSize());
        for (std::size_t i = 0; i < f->count(); ++i) bytes += f->elementText(i) + ",";
    }
    return bytes;
}

struct TankOrbit {
    std::vector<double> t, kelvin, shadow;
};

TankOrbit tankOverOrbits(ThermalRig& rig, double until, double sample) {
    TankOrbit out;
    rig.observe([&](double t) {
        if (std::fmod(t, sample) != 0.0) return;
        out.t.push_back(t);
        out.kelvin.push_back(rig.value("Tank.Thermal_Y_Temperature"));
        out.shadow.push_back(rig.value("Eclipse.Eclipse_Y_ShadowFraction"));
    });
    EXPECT_TRUE(rig.runTo(until));
    return out;
}

}  // namespace

// The tank starts mid-eclipse: it cools until the eclipse ends, warms through the lit arc, and
// cools again from the next entry (Fig 6.59: "its minimum just before the end of eclipse and
// the maximum just before the eclipse"). Here the extremes fall within two task periods of the
// shadow's edges (the edge is seen at the next 10 s step, and the penumbra lasts 10 s).
TEST(ThermalScenario, TankIsColdestAtEclipseExitAndHottestAtEclipseEntry) {
    ThermalRig rig(repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    parkTheBar(rig);
    const TankOrbit o = tankOverOrbits(rig, kOrbit, 10.0);
    ASSERT_GT(o.t.size(), 500u);
    EXPECT_EQ(o.shadow.front(), 1.0);  // starts in the umbra
    double exit = -1, entry = -1;
    for (std::size_t i = 1; i < o.t.size(); ++i) {
        if (exit < 0 && o.shadow[i - 1] > 0.0 && o.shadow[i] == 0.0) exit = o.t[i];
        if (exit > 0 && entry < 0 && o.shadow[i - 1] == 0.0 && o.shadow[i] > 0.0) entry = o.t[i];
    }
    EXPECT_NEAR(exit, 1028.0, 10.0);
    EXPECT_NEAR(entry, 4900.0, 10.0);
    const auto coldest = std::min_element(o.kelvin.begin(), o.kelvin.end()) - o.kelvin.begin();
    const auto hottest = std::max_element(o.kelvin.begin(), o.kelvin.end()) - o.kelvin.begin();
    EXPECT_NEAR(o.t[coldest], exit, 20.0);
    EXPECT_NEAR(o.t[hottest], entry, 20.0);
    // About 2 K of swing around 0 °C, as Fig 6.59's 0.5 °C peaks.
    EXPECT_NEAR(o.kelvin[coldest], 272.1, 0.2);
    EXPECT_NEAR(o.kelvin[hottest], 274.2, 0.2);
}

// Thesis 6.12.2: at the end of the second orbit the emissivity goes from 0.7 to 0.6 and the
// mean temperature rises; the end-of-eclipse low and the end-of-light high of the third orbit
// rise too. Run as the thesis did, with the orbit's task every 10 s.
TEST(ThermalScenario, EmissivityOfPointSixRaisesTheOrbitMean) {
    double mean[2], low[2], high[2];
    for (int run = 0; run < 2; ++run) {
        ThermalRig rig(repositoryPath("scenarios/thermal"));
        ASSERT_TRUE(rig.ok()) << rig.firstError();
        parkTheBar(rig);
        rig.reschedule("Orbit", 10.0);
        ASSERT_TRUE(rig.runTo(2 * kOrbit - 1.0));
        if (run == 1) rig.set("Tank.Thermal_P_Emissivity", "0.6");
        const TankOrbit third = tankOverOrbits(rig, 3 * kOrbit, 10.0);
        double sum = 0.0;
        for (double k : third.kelvin) sum += k;
        mean[run] = sum / static_cast<double>(third.kelvin.size());
        low[run] = *std::min_element(third.kelvin.begin(), third.kelvin.end());
        high[run] = *std::max_element(third.kelvin.begin(), third.kelvin.end());
    }
    // The tank's time constant is about 50 000 s: within one orbit the change shows as 0.4 K on
    // the mean and 0.7 K on the peak (Fig 6.59: about 1 K on the peak).
    EXPECT_GT(mean[1], mean[0] + 0.3);
    EXPECT_GT(low[1], low[0]);
    EXPECT_GT(high[1], high[0] + 0.5);
}

// The tank at 1 s and at 10 s over an orbit: the same temperatures within 0.02 K. The only
// difference is where a step sees the shadow's edge: 10 s of 42 W on 27 827 J/K is 0.015 K.
TEST(ThermalScenario, TankResultsDoNotDependOnTheTaskPeriod) {
    TankOrbit runs[2];
    for (int i = 0; i < 2; ++i) {
        ThermalRig rig(repositoryPath("scenarios/thermal"));
        ASSERT_TRUE(rig.ok()) << rig.firstError();
        parkTheBar(rig);
        if (i == 1) rig.set("@TankStep", "1");
        runs[i] = tankOverOrbits(rig, kOrbit, 10.0);
    }
    ASSERT_EQ(runs[0].kelvin.size(), runs[1].kelvin.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < runs[0].kelvin.size(); ++k)
        worst = std::max(worst, std::abs(runs[0].kelvin[k] - runs[1].kelvin[k]));
    EXPECT_LT(worst, 0.02);
    EXPECT_GT(worst, 0.0);
}

// The adapter's reschedule option: a value that passes sets the step and the task's period, and
// the journal holds both commands (what a replay needs, with no adapter).
TEST(ThermalScenario, SettingTheStepThroughItsAdapterReschedulesTheTask) {
    ThermalRig rig(repositoryPath("scenarios/thermal/bar.leme"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    ASSERT_TRUE(rig.runTo(100));
    EXPECT_EQ(periodOf(*rig.sim, "BarThermal"), 10 * kNanosecondsPerSecond);
    rig.set("@BarStep", "1");
    EXPECT_EQ(rig.value("Bar.Thermal_P_SimTimeStep"), 1.0);
    EXPECT_EQ(periodOf(*rig.sim, "BarThermal"), kNanosecondsPerSecond);
    const auto& journal = rig.sim->journal();
    auto words = [](std::string text) {  // the entry without its column alignment
        std::string out;
        bool space = false;
        for (char c : text) {
            if (c == ' ') {
                space = !out.empty();
                continue;
            }
            if (space) out += ' ';
            space = false;
            out += c;
        }
        return out;
    };
    ASSERT_EQ(journal.size(), 2u);
    EXPECT_EQ(words(formatJournalEntry(journal[0])), "110 set Bar.Thermal_P_SimTimeStep 1");
    EXPECT_EQ(words(formatJournalEntry(journal[1])), "110 reschedule BarThermal 1");
    ASSERT_TRUE(rig.runTo(115));
    EXPECT_EQ(rig.value("Bar.Thermal_Y_Interval"), 1.0);
    // The adapter clamps to its min (0.01 s), and the period follows the clamped value.
    ASSERT_TRUE(rig.command(SteeringAction::Set, "@BarStep", "0.001"));
    EXPECT_EQ(periodOf(*rig.sim, "BarThermal"), 10'000'000);
    rig.set("@BarStep", "1");
    // A refused value changes neither.
    EXPECT_FALSE(rig.command(SteeringAction::Set, "@BarStep", "fast"));
    EXPECT_EQ(periodOf(*rig.sim, "BarThermal"), kNanosecondsPerSecond);
    // A force and its unforce: the period follows the parameter back.
    ASSERT_TRUE(rig.command(SteeringAction::Force, "@BarStep", "5"));
    EXPECT_EQ(periodOf(*rig.sim, "BarThermal"), 5 * kNanosecondsPerSecond);
    ASSERT_TRUE(rig.command(SteeringAction::Unforce, "@BarStep", ""));
    EXPECT_EQ(rig.value("Bar.Thermal_P_SimTimeStep"), 1.0);
    EXPECT_EQ(periodOf(*rig.sim, "BarThermal"), kNanosecondsPerSecond);
    // (The 5 s grid had moved the next run to 120 s, where the 1 s grid resumes.)
    ASSERT_TRUE(rig.runTo(120));
    EXPECT_EQ(rig.value("Bar.Thermal_Y_Interval"), 5.0);
    // A step set without the adapter leaves the schedule alone (and the model says so).
    rig.set("Bar.Thermal_P_SimTimeStep", "2");
    ASSERT_TRUE(rig.runTo(125));
    EXPECT_EQ(rig.value("Bar.Thermal_Y_Interval"), 1.0);
}

TEST(ThermalScenario, AnAdapterThatCannotRescheduleIsALoadError) {
    ScratchFolder dir;
    const std::string base = "include " + repositoryPath("scenarios/thermal/bar.leme") + "\n";
    {
        ThermalRig rig(dir.write("a.leme", base + "adapter S -> Bar.Thermal_P_SimTimeStep "
                                                  "reschedule Nope\n"));
        ASSERT_FALSE(rig.ok());
        EXPECT_EQ(rig.firstError(),
                  dir.path() + "/a.leme:2:14: error: adapter @S: unknown task Nope");
    }
    {
        ThermalRig rig(dir.write("b.leme", base + "adapter S -> Bar.Thermal_U_SunPosition_J "
                                                  "reschedule BarThermal\n"));
        ASSERT_FALSE(rig.ok());
        EXPECT_NE(rig.firstError().find("b.leme:2:14: error: adapter @S: reschedule needs a "
                                        "double field (seconds)"),
                  std::string::npos)
            << rig.firstError();
    }
    {
        ThermalRig rig(dir.write("c.leme", base + "adapter S -> Bar.Thermal_P_SimTimeStep "
                                                  "reschedule Bar\n"));
        ASSERT_FALSE(rig.ok());  // Bar's entry point shares its task with the heater's
        EXPECT_NE(rig.firstError().find("has no task of its own"), std::string::npos)
            << rig.firstError();
    }
}

// A session steered live and its journal replayed on a fresh load give the same bits.
TEST(ThermalScenario, AJournalReplaysBitForBit) {
    ThermalRig live(repositoryPath("scenarios/thermal/bar.leme"));
    ASSERT_TRUE(live.ok()) << live.firstError();
    ASSERT_TRUE(live.runTo(100));
    live.set("@BarStep", "1");
    ASSERT_TRUE(live.runTo(233));
    live.set("@BarStep", "10");
    live.set("Bar.Thermal_P_Emissivity", "0.5");
    ASSERT_TRUE(live.runTo(400));

    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal(formatJournal(live.sim->journal()), "live", entries, error)) << error;
    ThermalRig replay(repositoryPath("scenarios/thermal/bar.leme"));
    ASSERT_TRUE(replay.ok());
    replay.sim->scheduleJournal(entries);
    ASSERT_TRUE(replay.runTo(400));
    EXPECT_EQ(everything(*replay.sim), everything(*live.sim));
}

// CVODE is re-initialised each interval (KLU's factorisation too), so a snapshot needs nothing
// of it: a restored run, in a fresh load or in the same one, goes on bit for bit.
TEST(ThermalScenario, SnapshotsRestoreBitForBitWithEachLinearSolver) {
    for (const char* solver : {"Band", "Sparse"}) {
        SCOPED_TRACE(solver);
        ThermalRig first(repositoryPath("scenarios/thermal/bar.leme"));
        ASSERT_TRUE(first.ok());
        first.set("Bar.Thermal_P_LinearSolver", solver);
        first.set("@BarStep", "1");
        ASSERT_TRUE(first.runTo(150));
        const auto snapshot = encodeSnapshot(*first.sim);
        ASSERT_TRUE(first.runTo(300));
        const std::string expected = everything(*first.sim);
        EXPECT_EQ(first.sim->findField("Bar.Thermal_Y_LinearSolver")->elementText(0), solver);

        ThermalRig second(repositoryPath("scenarios/thermal/bar.leme"));
        ASSERT_TRUE(second.ok());
        ASSERT_TRUE(restoreSnapshot(*second.sim, snapshot, "memory"));
        ASSERT_TRUE(second.runTo(300));
        EXPECT_EQ(everything(*second.sim), expected);

        ASSERT_TRUE(restoreSnapshot(*first.sim, snapshot, "memory"));
        ASSERT_TRUE(first.runTo(300));
        EXPECT_EQ(everything(*first.sim), expected);
    }
}

// Band, KLU and dense LU solve the same Newton systems: the same temperatures to round-off.
TEST(ThermalScenario, TheLinearSolversAgree) {
    std::vector<double> results[3];
    const char* solvers[] = {"Band", "Sparse", "Dense"};
    for (int i = 0; i < 3; ++i) {
        ThermalRig rig(repositoryPath("scenarios/thermal/bar.leme"));
        ASSERT_TRUE(rig.ok());
        rig.set("Bar.Thermal_P_LinearSolver", solvers[i]);
        ASSERT_TRUE(rig.runTo(60));
        EXPECT_EQ(rig.sim->findField("Bar.Thermal_Y_LinearSolver")->elementText(0), solvers[i]);
        for (std::size_t k = 0; k < 500; ++k)
            results[i].push_back(rig.value("Bar.Thermal_Y_Temperature", k));
    }
    for (int i = 1; i < 3; ++i) {
        for (std::size_t k = 0; k < 500; ++k)
            EXPECT_NEAR(results[i][k], results[0][k], 1e-9) << solvers[i] << " node " << k;
    }
}

}  // namespace leme

namespace leme {

// scenarios/thermal/thesis.journal after the first act (the bar at 1 Hz at the first switch-on,
// 1010 s here, thesis 6.12.2: "turned on for the first time at t = 1000s"): the switch-off at
// 1071 s (thesis: paused "around t = 1057" after it), the bar and the orbit back to 10 s at
// 3044 s, the tank's emissivity to 0.6 at the end of the second orbit.
TEST(ThermalScenario, TheThesisSequenceReplays) {
    ThermalRig rig(repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    std::vector<JournalEntry> entries;
    std::string error;
    std::ifstream in(repositoryPath("scenarios/thermal/thesis.journal"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_TRUE(parseJournal(text, "thesis.journal", entries, error)) << error;
    ASSERT_EQ(entries.size(), 4u);
    double firstOn = -1, firstOff = -1;
    rig.observe([&](double t) {
        const double switches = rig.value("Heater.Heater_Y_Switches");
        if (switches >= 1 && firstOn < 0) firstOn = t;
        if (switches >= 2 && firstOff < 0) firstOff = t;
    });
    ASSERT_TRUE(rig.runTo(1010));
    EXPECT_EQ(firstOn, 1010.0);
    rig.set("@BarStep", "1");  // the breakpoint's act
    rig.sim->scheduleJournal(entries, "thesis.journal");
    ASSERT_TRUE(rig.runTo(3040));
    EXPECT_EQ(firstOff, 1071.0);
    EXPECT_EQ(periodOf(*rig.sim, "BarThermal"), kNanosecondsPerSecond);
    EXPECT_EQ(periodOf(*rig.sim, "Orbit"), 100'000'000);
    ASSERT_TRUE(rig.runTo(11860));
    EXPECT_EQ(periodOf(*rig.sim, "BarThermal"), 10 * kNanosecondsPerSecond);
    EXPECT_EQ(periodOf(*rig.sim, "Orbit"), 10 * kNanosecondsPerSecond);
    EXPECT_EQ(rig.value("Bar.Thermal_Y_Interval"), 10.0);
    EXPECT_EQ(rig.value("Tank.Thermal_P_Emissivity"), 0.6);
}

// thesis-whole.journal in one run gives the bits of the breakpoint's path that docs/thermal.md
// walks: stop at the first switch-on, snapshot, restore in a fresh load, @BarStep 1 there, then
// thesis.journal. Compared at 3100 s, past the journal's acts at 1010 and 3044 s.
TEST(ThermalScenario, TheWholeJournalIsTheBreakpointsPath) {
    auto journal = [](const std::string& name) {
        std::vector<JournalEntry> entries;
        std::string error;
        std::ifstream in(repositoryPath("scenarios/thermal/" + name));
        const std::string text((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        EXPECT_TRUE(parseJournal(text, name, entries, error)) << error;
        return entries;
    };
    ThermalRig whole(repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(whole.ok()) << whole.firstError();
    whole.sim->scheduleJournal(journal("thesis-whole.journal"), "thesis-whole.journal");
    ASSERT_TRUE(whole.runTo(3100));

    ThermalRig first(repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(first.ok());
    ASSERT_TRUE(first.runTo(1010));
    ASSERT_EQ(first.value("Heater.Heater_Y_Switches"), 1.0);  // the breakpoint: just on
    const auto snapshot = encodeSnapshot(*first.sim);
    ThermalRig stepped(repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(stepped.ok());
    ASSERT_TRUE(restoreSnapshot(*stepped.sim, snapshot, "memory"));
    stepped.set("@BarStep", "1");
    stepped.sim->scheduleJournal(journal("thesis.journal"), "thesis.journal");
    ASSERT_TRUE(stepped.runTo(3100));
    EXPECT_EQ(everything(*stepped.sim), everything(*whole.sim));
    EXPECT_EQ(stepped.value("Bar.Thermal_Y_Interval"), 10.0);
}

}  // namespace leme
