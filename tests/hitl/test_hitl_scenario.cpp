// scenarios/hitl with leme-obc on a pseudo-terminal, both as separate processes, run accelerated
// ten times with the OBC's cycle divided by ten (docs/obc-protocol.md, "Time"), so the OBC still
// cycles once per simulated second.
// References: the initial geometry (60 deg off the Sun by construction of the scenario); the SVF
// run (the same spacecraft with the on-board models in the simulator) for the final pointing
// error, within the 0.5 deg; the OBC's 1 Hz cycle for the torque staircase; the 5 s
// timeout for the link fault.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "tests/hitl/child_process.h"
#include "tests/hitl/pty_pair.h"
#include "tests/hitl/run_output.h"

namespace leme {

namespace {

using namespace std::chrono_literals;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

using testing::Csv;
using testing::finalValue;
using testing::readCsv;
using testing::tempPath;

const std::string kFields =
    "ObcIF.ObcIF_Y_Torque_B,ObcIF.ObcIF_Y_LinkFault,ObcIF.ObcIF_Y_ObcCycle,"
    "Monitor.Mon_Y_SunPointingError";

std::vector<std::string> hitlRun(const std::string& device, const std::string& until,
                                 const std::string& csv) {
    return {LEME_CLI,
            "run",
            std::string(LEME_SOURCE_DIR) + "/scenarios/hitl",
            "--until",
            until,
            "--mode",
            "accelerated:10",
            "--set",
            "ObcIF.ObcIF_P_Device=" + device,
            "--record",
            csv,
            "--fields",
            kFields,
            "--print-final",
            "Monitor.Mon_Y_SunPointingError,ObcIF.ObcIF_Y_LinkFault"};
}

std::vector<std::string> obc(const std::string& device) {
    return {LEME_OBC, "--device", device, "--cycle", "0.1"};
}

bool torqueChanged(const Csv& c, std::size_t i) {
    return testing::vectorChanged(c, "ObcIF.ObcIF_Y_Torque_B", i);
}

}  // namespace

TEST(HitlScenario, SunPointingConvergesOnTheObcStaircaseAsInTheSvf) {
    testing::PtyPair pty;
    testing::ChildProcess board(obc(pty.pathB()), tempPath("obc.log"));
    const std::string csvPath = tempPath("converge.csv");
    testing::ChildProcess sim(hitlRun(pty.pathA(), "60", csvPath), tempPath("sim.log"));
    ASSERT_EQ(sim.wait(), 0) << sim.output();
    const std::string hitl = sim.output();

    // The SVF: the baseline's on-board models with the hitl scenario's initial conditions.
    testing::ChildProcess svf(
        {LEME_CLI, "run", std::string(LEME_SOURCE_DIR) + "/scenarios/baseline", "--until", "60",
         "--set", "SCDynamics.SCDyn_Y_Attitude_J=[0,0,0.5,0.8660254037844386]", "--set",
         "Controller.Ctrl_P_Mode=SunPointing", "--print-final", "Monitor.Mon_Y_SunPointingError"},
        tempPath("svf.log"));
    ASSERT_EQ(svf.wait(), 0) << svf.output();

    const Csv c = readCsv(csvPath);
    ASSERT_GT(c.rows.size(), 500U);
    EXPECT_NEAR(c.at(0, "Monitor.Mon_Y_SunPointingError"), 60 * kDeg, 1 * kDeg);
    const double hitlFinal = finalValue(hitl, "Monitor.Mon_Y_SunPointingError");
    const double svfFinal = finalValue(svf.output(), "Monitor.Mon_Y_SunPointingError");
    EXPECT_LT(hitlFinal, 6 * kDeg);  // converged (the CSS see the albedo: ~4 deg in both)
    EXPECT_NEAR(hitlFinal, svfFinal, 0.5 * kDeg);

    // The staircase: the torque changes only when a new OBC cycle's frame arrives, and the
    // cycles come about once per simulated second. Wall-clock jitter (a loaded machine) moves
    // single arrivals by a few steps, so the rate is checked over the whole run.
    std::size_t changes = 0;
    for (std::size_t i = 1; i < c.rows.size(); ++i) {
        EXPECT_EQ(c.at(i, "ObcIF.ObcIF_Y_LinkFault"), 0) << "at t=" << c.at(i, "time");
        if (!torqueChanged(c, i)) continue;
        ++changes;
        EXPECT_GT(c.at(i, "ObcIF.ObcIF_Y_ObcCycle"), c.at(i - 1, "ObcIF.ObcIF_Y_ObcCycle"))
            << "the torque changed without an OBC cycle at t=" << c.at(i, "time");
    }
    std::size_t first = 0;
    while (first < c.rows.size() && c.at(first, "ObcIF.ObcIF_Y_ObcCycle") == 0) ++first;
    ASSERT_LT(first, c.rows.size());
    const std::size_t last = c.rows.size() - 1;
    const double cycles =
        c.at(last, "ObcIF.ObcIF_Y_ObcCycle") - c.at(first, "ObcIF.ObcIF_Y_ObcCycle");
    const double period = (c.at(last, "time") - c.at(first, "time")) / cycles;
    EXPECT_NEAR(period, 1.0, 0.2);                          // simulated seconds per OBC cycle
    EXPECT_GE(static_cast<double>(changes), 0.8 * cycles);  // (a cycle may repeat a torque)
}

TEST(HitlScenario, KillingTheObcRaisesTheFaultAndRestartingItClearsIt) {
    testing::PtyPair pty;
    auto board = std::make_unique<testing::ChildProcess>(obc(pty.pathB()), tempPath("obc1.log"));
    const std::string csvPath = tempPath("kill.csv");
    testing::ChildProcess sim(hitlRun(pty.pathA(), "40", csvPath), tempPath("simk.log"));
    std::this_thread::sleep_for(1200ms);  // about 12 s of simulation
    board->kill();
    std::this_thread::sleep_for(1000ms);  // 10 s without the OBC: longer than the 5 s timeout
    board = std::make_unique<testing::ChildProcess>(obc(pty.pathB()), tempPath("obc2.log"));
    ASSERT_EQ(sim.wait(), 0) << sim.output();
    EXPECT_NE(sim.output().find("link fault"), std::string::npos) << sim.output();

    const Csv c = readCsv(csvPath);
    // The simulation kept running: every 0.1 s step up to 40 s is there.
    ASSERT_EQ(c.rows.size(), 401U);
    std::size_t raised = 0;
    for (std::size_t i = 1; i < c.rows.size() && !raised; ++i) {
        if (c.at(i, "ObcIF.ObcIF_Y_LinkFault") != 0) raised = i;
    }
    ASSERT_GT(raised, 0U) << "the fault never rose";
    std::size_t lastCommand = raised;
    while (lastCommand > 1 && c.at(lastCommand, "ObcIF.ObcIF_Y_ObcCycle") ==
                                  c.at(lastCommand - 1, "ObcIF.ObcIF_Y_ObcCycle")) {
        --lastCommand;
    }
    const double silence = c.at(raised, "time") - c.at(lastCommand, "time");
    EXPECT_GT(silence, 5.0);
    EXPECT_LE(silence, 5.0 + 0.1 + 1e-6);  // raised at the first step past the timeout
    std::size_t cleared = 0;
    for (std::size_t i = raised; i < c.rows.size(); ++i) {
        if (c.at(i, "ObcIF.ObcIF_Y_LinkFault") == 0) {
            cleared = i;
            break;
        }
        // Held: the torque of the last command frame.
        EXPECT_FALSE(torqueChanged(c, i)) << "at t=" << c.at(i, "time");
    }
    ASSERT_GT(cleared, raised) << "the fault never cleared";
    // The new OBC process counts its cycles from 1 again.
    EXPECT_LT(c.at(cleared, "ObcIF.ObcIF_Y_ObcCycle"), c.at(lastCommand, "ObcIF.ObcIF_Y_ObcCycle"));
    EXPECT_NE(sim.output().find("ObcIF.ObcIF_Y_LinkFault = false"), std::string::npos);
}

}  // namespace leme
