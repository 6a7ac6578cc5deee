// scenarios/hitl against the OBC firmware: the flight core and the protocol cross-compiled for
// the Cortex-M4F, running in QEMU's mps2-an386 with UART0 on a pseudo-terminal, exactly as
//   qemu-system-arm -M mps2-an386 -nographic -serial pty -kernel leme-obc-fw.elf
// The test firmware cycles every 0.5 s of its SysTick clock and the simulation runs twice as
// fast as real time: one OBC cycle per simulated second. (QEMU hands the guest UART one byte per
// main-loop turn, which keeps up with 2x real time but not 10x.)
// References: the SVF run for the final pointing error (0.5 deg, the issue); the OBC's 1 Hz
// cycle for the staircase; 60 deg initial error by construction.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <thread>

#include "tests/hitl/child_process.h"
#include "tests/hitl/run_output.h"

namespace leme {

namespace {

using namespace std::chrono_literals;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// QEMU says where it put the UART: "char device redirected to /dev/pts/N (label serial0)".
std::string waitForPty(const testing::ChildProcess& qemu) {
    const std::regex pts("redirected to (/dev/pts/[0-9]+)");
    for (int i = 0; i < 100; ++i) {
        std::smatch m;
        const std::string out = qemu.output();
        if (std::regex_search(out, m, pts)) return m[1];
        std::this_thread::sleep_for(50ms);
    }
    return {};
}

}  // namespace

TEST(HitlFirmware, SunPointingWithTheFirmwareInQemuMatchesTheSvf) {
    testing::ChildProcess qemu({"/usr/bin/qemu-system-arm", "-M", "mps2-an386", "-nographic",
                                "-serial", "pty", "-kernel", LEME_FIRMWARE},
                               testing::tempPath("qemu.log"));
    const std::string device = waitForPty(qemu);
    ASSERT_FALSE(device.empty()) << qemu.output();

    const std::string csvPath = testing::tempPath("fw.csv");
    testing::ChildProcess sim(
        {LEME_CLI, "run", std::string(LEME_SOURCE_DIR) + "/scenarios/hitl", "--until", "30",
         "--mode", "accelerated:2", "--set", "ObcIF.ObcIF_P_Device=" + device, "--record", csvPath,
         "--fields",
         "ObcIF.ObcIF_Y_Torque_B,ObcIF.ObcIF_Y_LinkFault,ObcIF.ObcIF_Y_ObcCycle,"
         "ObcIF.ObcIF_Y_BadFrames,Monitor.Mon_Y_SunPointingError",
         "--print-final", "Monitor.Mon_Y_SunPointingError"},
        testing::tempPath("simfw.log"));
    ASSERT_EQ(sim.wait(), 0) << sim.output();

    // The SVF: the baseline's on-board models with the hitl scenario's initial conditions.
    testing::ChildProcess svf(
        {LEME_CLI, "run", std::string(LEME_SOURCE_DIR) + "/scenarios/baseline", "--until", "30",
         "--set", "SCDynamics.SCDyn_Y_Attitude_J=[0,0,0.5,0.8660254037844386]", "--set",
         "Controller.Ctrl_P_Mode=SunPointing", "--print-final", "Monitor.Mon_Y_SunPointingError"},
        testing::tempPath("svffw.log"));
    ASSERT_EQ(svf.wait(), 0) << svf.output();

    const testing::Csv c = testing::readCsv(csvPath);
    ASSERT_EQ(c.rows.size(), 301U);
    EXPECT_NEAR(c.at(0, "Monitor.Mon_Y_SunPointingError"), 60 * kDeg, 1 * kDeg);
    const double fw = testing::finalValue(sim.output(), "Monitor.Mon_Y_SunPointingError");
    const double ref = testing::finalValue(svf.output(), "Monitor.Mon_Y_SunPointingError");
    EXPECT_LT(fw, 10 * kDeg);  // from 60 deg
    EXPECT_NEAR(fw, ref, 0.5 * kDeg);

    std::size_t first = 0;
    while (first < c.rows.size() && c.at(first, "ObcIF.ObcIF_Y_ObcCycle") == 0) ++first;
    ASSERT_LT(first, c.rows.size()) << "no command frame from the firmware";
    for (std::size_t i = first + 1; i < c.rows.size(); ++i) {
        EXPECT_EQ(c.at(i, "ObcIF.ObcIF_Y_LinkFault"), 0) << "at t=" << c.at(i, "time");
        if (testing::vectorChanged(c, "ObcIF.ObcIF_Y_Torque_B", i)) {
            EXPECT_GT(c.at(i, "ObcIF.ObcIF_Y_ObcCycle"), c.at(i - 1, "ObcIF.ObcIF_Y_ObcCycle"))
                << "the torque changed without an OBC cycle at t=" << c.at(i, "time");
        }
    }
    const std::size_t last = c.rows.size() - 1;
    const double cycles =
        c.at(last, "ObcIF.ObcIF_Y_ObcCycle") - c.at(first, "ObcIF.ObcIF_Y_ObcCycle");
    EXPECT_NEAR((c.at(last, "time") - c.at(first, "time")) / cycles, 1.0, 0.2);
    EXPECT_EQ(c.at(last, "ObcIF.ObcIF_Y_BadFrames"), 0);
}

}  // namespace leme
