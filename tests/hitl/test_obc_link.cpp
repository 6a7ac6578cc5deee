// ObcIF and its serial link against a peer on a pseudo-terminal pair: garbage, truncated and
// oversized frames are dropped and counted, a silent peer raises the link fault after the
// timeout while the commands are held, and the device cannot change while the port is open.
// References: the byte counts the test injects; the commanded floats (identity); the 5 s timeout
// of the issue (thesis: the thermal link's).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "kernel/field_string.h"
#include "kernel/logger.h"
#include "kernel/simulator.h"
#include "models/hitl/obc_if.h"
#include "models/hitl/serial_port.h"
#include "models/obc/link/obc_frame.h"
#include "models/obc/link/obc_parser.h"
#include "tests/hitl/pty_pair.h"

namespace leme {

namespace {

using namespace std::chrono_literals;

Literal lit(std::string_view text) { return *parseLiteral(text); }

// The simulator with ObcIF alone at 10 Hz, stepped by hand so the test sets the pace.
struct LinkBench {
    testing::PtyPair pty;
    std::unique_ptr<Simulator> sim = std::make_unique<Simulator>();
    models::SerialPort peer;  // the test plays the OBC on the B side
    obc_parser parser{};

    LinkBench() {
        sim->addModel(std::make_unique<models::ObcIF>("ObcIF"));
        sim->configure();
        sim->connect();
        auto& task = sim->scheduler().addTask("Link", {sim->findEntryPoint("ObcIF.Step")});
        sim->scheduler().schedule(task, 0, 100'000'000, -1);
        sim->initialise();
        EXPECT_TRUE(field("ObcIF.ObcIF_P_Device")->set(lit(pty.pathA())));
        std::string error;
        EXPECT_TRUE(peer.open({pty.pathB()}, error)) << error;
        obc_parser_init(&parser);
    }
    Field* field(const std::string& path) { return sim->findField(path); }
    double number(const std::string& path, std::size_t i = 0) {
        return field(path)->elementAsDouble(i);
    }
    // One simulation step, then a pause so the link thread can move bytes.
    void step(std::chrono::milliseconds pause = 10ms) {
        ASSERT_TRUE(sim->step());
        std::this_thread::sleep_for(pause);
    }
    double now() const { return nanosecondsToSeconds(sim->timeKeeper().simulationTime()); }
    // Steps until the condition holds or `limit` steps have run.
    template <typename F>
    bool stepUntil(F condition, int limit = 300) {
        for (int i = 0; i < limit; ++i) {
            if (condition()) return true;
            step();
        }
        return condition();
    }
    // Reads the sensor frames waiting on the peer side; returns the last sequence number.
    int lastSensorSequence() {
        std::uint8_t buffer[512];
        int last = -1;
        long n = 0;
        while ((n = peer.read(buffer, sizeof buffer, 20)) > 0) {
            std::size_t at = 0;
            while (at < static_cast<std::size_t>(n)) {
                at += obc_parser_feed(&parser, buffer + at, static_cast<std::size_t>(n) - at);
                obc_frame f;
                while (obc_parser_next(&parser, &f)) last = f.sequence;
            }
        }
        return last;
    }
    std::vector<std::uint8_t> commands(float tx, float ty, float tz, int answered) {
        obc_frame f{};
        f.type = OBC_FRAME_COMMANDS;
        f.count = OBC_CMD_COUNT;
        f.values[OBC_CMD_TORQUE_X] = tx;
        f.values[OBC_CMD_TORQUE_X + 1] = ty;
        f.values[OBC_CMD_TORQUE_X + 2] = tz;
        f.values[OBC_CMD_ARRAY_ANGLE] = 1.5f;
        f.values[OBC_CMD_CYCLE] = 7;
        f.values[OBC_CMD_ANSWERED_SEQ] = static_cast<float>(answered);
        std::vector<std::uint8_t> bytes(OBC_FRAME_MAX);
        bytes.resize(obc_frame_encode(&f, bytes.data(), bytes.size()));
        return bytes;
    }
    void reply(const std::vector<std::uint8_t>& bytes) {
        ASSERT_TRUE(peer.write(bytes.data(), bytes.size(), 200));
    }
};

}  // namespace

TEST(ObcLink, SendsSensorFramesAndTakesCommands) {
    LinkBench b;
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Connected") != 0; }));
    b.step(50ms);
    const int seq = b.lastSensorSequence();
    ASSERT_GE(seq, 0);  // sensor frames reached the peer
    b.reply(b.commands(0.25f, -0.5f, 0.125f, seq));
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_FramesReceived") == 1; }));
    b.step();
    // The commanded floats are published exactly (float -> double is exact).
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Torque_B", 0), 0.25);
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Torque_B", 1), -0.5);
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Torque_B", 2), 0.125);
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_ArrayAngle"), 1.5);
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_ObcCycle"), 7);
    // The round trip was measured from the answered sensor frame: positive, under a second.
    EXPECT_GT(b.number("ObcIF.ObcIF_Y_RoundTrip"), 0.0);
    EXPECT_LT(b.number("ObcIF.ObcIF_Y_RoundTrip"), 1.0);
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_BadFrames"), 0);
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_LinkFault"), 0);
}

TEST(ObcLink, GarbageTruncatedAndOversizedFramesAreCountedAndDropped) {
    LinkBench b;
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Connected") != 0; }));
    // Five bytes of noise without a sync byte: five garbage bytes.
    b.pty.injectToA({0x00, 0x11, 0x22, 0x33, 0x44});
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_GarbageBytes") == 5; }));
    // Half a frame, then silence: dropped as truncated after 50 ms of idle line.
    auto cut = b.commands(9, 9, 9, 0);
    cut.resize(cut.size() / 2);
    b.pty.injectToA(cut);
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_BadFrames") == 1; }));
    // A length byte over the maximum: oversized.
    auto big = b.commands(8, 8, 8, 0);
    big[5] = OBC_MAX_PAYLOAD + 4;
    b.pty.injectToA(big);
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_BadFrames") == 2; }));
    // None of them moved the commands; a good frame after them does.
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Torque_B", 0), 0.0);
    b.reply(b.commands(1, 2, 3, 0));
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Torque_B", 0) == 1.0; }));
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Torque_B", 2), 3.0);
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_BadFrames"), 2);
}

TEST(ObcLink, SilentPeerRaisesTheFaultAfterTheTimeoutAndHoldsTheCommands) {
    LinkBench b;
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Connected") != 0; }));
    b.reply(b.commands(0.5f, 0, 0, 0));
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_FramesReceived") == 1; }));
    const double lastCommand = b.now() - b.number("ObcIF.ObcIF_Y_CommandAge");
    b.pty.setSilent(true);
    // Stepping fast: the timeout is in simulation time (5 s default).
    for (int i = 0; i < 80 && b.number("ObcIF.ObcIF_Y_LinkFault") == 0; ++i) b.step(1ms);
    ASSERT_EQ(b.number("ObcIF.ObcIF_Y_LinkFault"), 1);
    const double raisedAfter = b.now() - lastCommand;
    EXPECT_GT(raisedAfter, 5.0);
    EXPECT_LE(raisedAfter, 5.0 + 0.1 + 1e-9);               // within one step of the timeout
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Torque_B", 0), 0.5);  // held
    bool logged = false;
    for (const LogEntry& e : b.sim->logger().entriesAfter(0)) {
        logged = logged ||
                 (e.level == LogLevel::Error && e.message.find("link fault") != std::string::npos);
    }
    EXPECT_TRUE(logged);
    // The peer speaks again: the fault clears and the new commands apply.
    b.pty.setSilent(false);
    b.reply(b.commands(-0.5f, 0, 0, 0));
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_LinkFault") == 0; }));
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Torque_B", 0), -0.5);
}

TEST(ObcLink, DeviceIsRefusedWhileConnectedAndReconnects) {
    LinkBench b;
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Connected") != 0; }));
    Result refused = b.field("ObcIF.ObcIF_P_Device")->set(lit("/dev/ttyACM0"));
    EXPECT_FALSE(refused);
    EXPECT_NE(refused.message.find("ObcIF.ObcIF_P_Device"), std::string::npos);
    EXPECT_NE(refused.message.find("open"), std::string::npos);
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Connect")->set(lit("false")));
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Connected") == 0; }));
    // A device that does not exist: set is accepted, the link retries without blocking steps.
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Device")->set(lit("/dev/leme-no-such-device")));
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Connect")->set(lit("true")));
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 20; ++i) ASSERT_TRUE(b.sim->step());
    EXPECT_LT(std::chrono::steady_clock::now() - start, 200ms);  // never waits for the device
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Connected"), 0);
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Connect")->set(lit("false")));
    b.step(50ms);
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Device")->set(lit(b.pty.pathA())));
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Connect")->set(lit("true")));
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Connected") != 0; }));
}

TEST(ObcLink, ConnectsByItselfWhenTheDeviceAppears) {
    // The device path is a symbolic link that does not exist yet, as a USB port before the
    // board is plugged in; then it appears.
    LinkBench b;
    const std::string path = ::testing::TempDir() + "leme-obc-device-" + std::to_string(getpid());
    ::unlink(path.c_str());
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Connect")->set(lit("false")));
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Connected") == 0; }));
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Device")->set(lit(quoteString(path))));
    ASSERT_TRUE(b.field("ObcIF.ObcIF_P_Connect")->set(lit("true")));
    for (int i = 0; i < 30; ++i) b.step();
    EXPECT_EQ(b.number("ObcIF.ObcIF_Y_Connected"), 0);
    ASSERT_EQ(::symlink(b.pty.pathA().c_str(), path.c_str()), 0);
    ASSERT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Connected") != 0; }));
    b.step(50ms);
    b.reply(b.commands(0.75f, 0, 0, b.lastSensorSequence()));
    EXPECT_TRUE(b.stepUntil([&] { return b.number("ObcIF.ObcIF_Y_Torque_B", 0) == 0.75; }));
    ::unlink(path.c_str());
}

}  // namespace leme
