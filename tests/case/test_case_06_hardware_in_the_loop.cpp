// Case study 6 (thesis 6.8, Fig 6.41): the embedded attitude controller in the loop. The
// spacecraft is set tumbling, commanded to Sun pointing at 60 s and to Nadir at 90 s, once with
// leme-obc and once with the firmware in QEMU as the OBC, and once with the on-board models
// (software only) for reference. The thesis's findings checked (its figure is a picture, so as
// shapes): the staircase torque of the OBC's 1 s cycle, the overshoot at least the software-only
// one, and the convergence to the Sun and then to nadir.
// Wall clock: leme-obc at ten times real time (--cycle 0.1), the firmware at twice (its 0.5 s
// build), so both still cycle once per simulated second (docs/obc-protocol.md, "Time").
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <regex>
#include <thread>

#include "tests/hitl/child_process.h"
#include "tests/hitl/pty_pair.h"
#include "tests/hitl/run_output.h"
#include "tests/sanitizer_build.h"

namespace leme {

namespace {

using namespace std::chrono_literals;
using testing::Csv;
using testing::readCsv;
using testing::tempPath;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kSunCommand = 60.0;    // s, hitl.journal
constexpr double kNadirCommand = 90.0;  // s
constexpr double kEnd = 180.0;          // s

const std::string kFolder =
    std::string(LEME_SOURCE_DIR) + "/scenarios/case-studies/06-hardware-in-the-loop";
const std::string kTruth =
    "SCDynamics.SCDyn_Y_Rate_B,SCDynamics.SCDyn_Y_Attitude_J,SCDynamics.SCDyn_Y_Position_J,"
    "Monitor.Mon_Y_SunPointingError";

std::vector<std::string> hitlRun(const std::string& device, const std::string& mode,
                                 const std::string& csv) {
    return {LEME_CLI,
            "run",
            kFolder,
            "--until",
            std::to_string(kEnd),
            "--mode",
            mode,
            "--journal",
            kFolder + "/hitl.journal",
            "--set",
            "ObcIF.ObcIF_P_Device=" + device,
            "--record",
            csv,
            "--fields",
            kTruth + ",ObcIF.ObcIF_Y_Torque_B,ObcIF.ObcIF_Y_LinkFault,ObcIF.ObcIF_Y_ObcCycle"};
}

// What a run did, read from its CSV: torque is the one the plant received.
struct Run {
    Csv csv;
    std::string torque;

    double time(std::size_t i) const { return csv.at(i, "time"); }
    Eigen::Vector3d vec(std::size_t i, const std::string& path) const {
        return {csv.at(i, path + "[0]"), csv.at(i, path + "[1]"), csv.at(i, path + "[2]")};
    }
    // Angle between body +Z and nadir, from the true attitude and position.
    double nadirError(std::size_t i) const {
        const Eigen::Quaterniond q(csv.at(i, "SCDynamics.SCDyn_Y_Attitude_J[3]"),
                                   csv.at(i, "SCDynamics.SCDyn_Y_Attitude_J[0]"),
                                   csv.at(i, "SCDynamics.SCDyn_Y_Attitude_J[1]"),
                                   csv.at(i, "SCDynamics.SCDyn_Y_Attitude_J[2]"));
        const Eigen::Vector3d z = q.normalized() * Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d nadir = -vec(i, "SCDynamics.SCDyn_Y_Position_J").normalized();
        return std::acos(std::clamp(z.dot(nadir), -1.0, 1.0));
    }
    double sunError(std::size_t i) const { return csv.at(i, "Monitor.Mon_Y_SunPointingError"); }
    std::size_t row(double t) const {
        std::size_t i = 0;
        while (i + 1 < csv.rows.size() && time(i) < t - 1e-6) ++i;
        return i;
    }
    // The largest rise of an error after it had fallen: how far it swings back past its best so
    // far. A monotone convergence gives 0; the thesis's "overshooting" gives the swing.
    template <class Error>
    double overshoot(double from, double to, Error error) const {
        double best = 1e9;
        double rise = 0;
        for (std::size_t i = row(from); i < row(to); ++i) {
            const double e = error(i);
            best = std::min(best, e);
            rise = std::max(rise, e - best);
        }
        return rise;
    }
    double sunOvershoot() const {
        return overshoot(kSunCommand, kNadirCommand, [this](std::size_t i) { return sunError(i); });
    }
    double nadirOvershoot() const {
        return overshoot(kNadirCommand, kEnd, [this](std::size_t i) { return nadirError(i); });
    }
    // Seconds from `from` until the error is under `limit` for good (before `to`); -1: never.
    template <class Error>
    double convergence(double from, double to, double limit, Error error) const {
        double since = -1;
        for (std::size_t i = row(from); i < row(to); ++i) {
            if (error(i) >= limit)
                since = -1;
            else if (since < 0)
                since = time(i) - from;
        }
        return since;
    }
    double sunConvergence() const {
        return convergence(kSunCommand, kNadirCommand, 1 * kDeg,
                           [this](std::size_t i) { return sunError(i); });
    }
    double nadirConvergence() const {
        return convergence(kNadirCommand, kEnd, 1 * kDeg,
                           [this](std::size_t i) { return nadirError(i); });
    }
    std::size_t torqueChanges(double from, double to) const {
        std::size_t n = 0;
        for (std::size_t i = row(from) + 1; i <= row(to); ++i) {
            if (testing::vectorChanged(csv, torque, i)) ++n;
        }
        return n;
    }
};

Run softwareOnly() {
    const std::string csv = tempPath("case06_svf.csv");
    testing::ChildProcess svf(
        {LEME_CLI, "run", kFolder + "/software-only.leme", "--until", std::to_string(kEnd),
         "--journal", kFolder + "/software-only.journal", "--record", csv, "--fields",
         kTruth + ",Controller.Ctrl_Y_Torque_B"},
        tempPath("case06_svf.log"));
    EXPECT_EQ(svf.wait(), 0) << svf.output();
    return {readCsv(csv), "Controller.Ctrl_Y_Torque_B"};
}

// The findings of Fig 6.41 for a run with an OBC, against the software-only run.
// `slowerToSettle`: whether the run's overshoot is large enough for its settling within 1 deg to
// come reliably later than the software-only run's (see the QEMU test).
void expectThesisFindings(const Run& hitl, const Run& svf, bool slowerToSettle = true) {
    ASSERT_EQ(hitl.csv.rows.size(), svf.csv.rows.size());
    ASSERT_GT(hitl.csv.rows.size(), 1700U);
    for (std::size_t i = 0; i < hitl.csv.rows.size(); ++i) {
        ASSERT_EQ(hitl.csv.at(i, "ObcIF.ObcIF_Y_LinkFault"), 0) << "at t=" << hitl.time(i);
    }

    // Tumbling at the Sun-pointing command: the same in both runs (stand-by until then, no
    // torque from either controller), well over a degree per second.
    const std::size_t sun = hitl.row(kSunCommand);
    EXPECT_GT(hitl.vec(sun, "SCDynamics.SCDyn_Y_Rate_B").norm(), 5 * kDeg);
    EXPECT_LT(
        (hitl.vec(sun, "SCDynamics.SCDyn_Y_Rate_B") - svf.vec(sun, "SCDynamics.SCDyn_Y_Rate_B"))
            .norm(),
        1e-9);

    // Sun pointing reached before the Nadir command, in both.
    for (const Run* r : {&hitl, &svf}) {
        EXPECT_LT(r->sunError(r->row(kNadirCommand) - 1), 2 * kDeg);
    }
    // "The delay on the communication and the discretization of the torque signal increases
    // the overshooting": at least the software-only one, in Sun pointing and in Nadir.
    EXPECT_GE(hitl.sunOvershoot(), svf.sunOvershoot());
    EXPECT_GE(hitl.nadirOvershoot(), svf.nadirOvershoot());
    // "In the graphical animation this slower convergence is clearly observed": to 1 deg.
    EXPECT_GE(svf.sunConvergence(), 0);
    EXPECT_GE(svf.nadirConvergence(), 0);
    EXPECT_GE(hitl.sunConvergence(), 0);
    EXPECT_GE(hitl.nadirConvergence(), 0);
    if (slowerToSettle) {
        EXPECT_GT(hitl.sunConvergence(), svf.sunConvergence());
        EXPECT_GT(hitl.nadirConvergence(), svf.nadirConvergence());
    }
    // Nadir reached by the end ("the convergence is even slower", three axes).
    const std::size_t end = hitl.csv.rows.size() - 1;
    EXPECT_LT(hitl.nadirError(end), 2 * kDeg);
    EXPECT_LT(svf.nadirError(end), 2 * kDeg);

    // The staircase: the OBC's torque changes about once per simulated second (its 1 s cycle),
    // the on-board models' at nearly every 0.1 s step.
    const double span = kEnd - kSunCommand;
    const double hitlChanges = static_cast<double>(hitl.torqueChanges(kSunCommand, kEnd));
    EXPECT_GT(hitlChanges, 0.8 * span);
    EXPECT_LT(hitlChanges, 1.2 * span);
    EXPECT_GT(static_cast<double>(svf.torqueChanges(kSunCommand, kEnd)), 8 * span);

    std::printf(
        "Sun overshoot HITL %.3f deg, SVF %.3f deg; nadir overshoot HITL %.3f deg, SVF "
        "%.3f deg; to 1 deg: Sun HITL %.1f s, SVF %.1f s; nadir HITL %.1f s, SVF %.1f s\n",
        hitl.sunOvershoot() / kDeg, svf.sunOvershoot() / kDeg, hitl.nadirOvershoot() / kDeg,
        svf.nadirOvershoot() / kDeg, hitl.sunConvergence(), svf.sunConvergence(),
        hitl.nadirConvergence(), svf.nadirConvergence());
}

}  // namespace

TEST(Case06HardwareInTheLoop, LemeObcPointsToTheSunThenNadirWithAStaircaseAndMoreOvershoot) {
    testing::PtyPair pty;
    testing::ChildProcess board({LEME_OBC, "--device", pty.pathB(), "--cycle", "0.1"},
                                tempPath("case06_obc.log"));
    const std::string csv = tempPath("case06_obc.csv");
    testing::ChildProcess sim(hitlRun(pty.pathA(), "accelerated:10", csv),
                              tempPath("case06_sim.log"));
    ASSERT_EQ(sim.wait(), 0) << sim.output();
    // Where the OBC's answer falls in the simulated second depends on the wall clock. In the
    // ordinary build its Sun-pointing overshoot was 3.5-4.9 deg and it settled 0.2-0.5 s after
    // the software-only run. In the sanitizer builds, slower, it was 2.12 deg in 5 of 8 runs (ASan
    // and TSan, at ten and at five times real time), settling from 0.4 s before the software-only
    // run to 0.1 s after. The overshoot and the staircase hold in both builds; settling later is
    // held only in the ordinary one.
    expectThesisFindings({readCsv(csv), "ObcIF.ObcIF_Y_Torque_B"}, softwareOnly(),
                         !kSanitizerBuild);
}

#ifdef LEME_FIRMWARE
namespace {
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
#endif

TEST(Case06HardwareInTheLoop, FirmwareInQemuPointsToTheSunThenNadirWithAStaircaseAndMoreOvershoot) {
#ifndef LEME_FIRMWARE
    GTEST_SKIP() << "the OBC firmware is not built (no arm-none-eabi-gcc): the QEMU run is skipped";
#else
    testing::ChildProcess qemu({"/usr/bin/qemu-system-arm", "-M", "mps2-an386", "-nographic",
                                "-serial", "pty", "-kernel", LEME_FIRMWARE},
                               tempPath("case06_qemu.log"));
    const std::string device = waitForPty(qemu);
    ASSERT_FALSE(device.empty()) << qemu.output();
    const std::string csv = tempPath("case06_fw.csv");
    testing::ChildProcess sim(hitlRun(device, "accelerated:2", csv), tempPath("case06_simfw.log"));
    ASSERT_EQ(sim.wait(), 0) << sim.output();
    // The firmware's timing follows QEMU's wall clock: its Sun-pointing overshoot was 1.5-2.8 deg
    // from run to run, and with so little overshoot its settling within 1 deg came 0.4 s before
    // or after the software-only run's. The overshoot and the staircase are its findings.
    expectThesisFindings({readCsv(csv), "ObcIF.ObcIF_Y_Torque_B"}, softwareOnly(), false);
#endif
}

}  // namespace leme
