// Time modes and the command queue. Pacing is checked only from below (real time may never run
// ahead of the wall clock); how fast anything runs is for the benchmarks.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "tests/test_support.h"

namespace leme {

using testing::lit;
using testing::TwoProbes;
using Clock = std::chrono::steady_clock;

namespace {
double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}
}  // namespace

TEST(TimeModes, RealTimeNeverRunsAheadOfTheWallClock) {
    TwoProbes t;
    t.sim->timeKeeper().setSpeed({SpeedMode::RealTime, 1.0});
    const auto start = Clock::now();
    ASSERT_TRUE(t.sim->run(300'000'000));  // instants 0..0.3
    EXPECT_GE(secondsSince(start), 0.299);
    EXPECT_EQ(t.a->steps, 4);
}

TEST(TimeModes, AcceleratedRunsAtItsFactor) {
    TwoProbes t;
    t.sim->timeKeeper().setSpeed({SpeedMode::Accelerated, 10.0});
    const auto start = Clock::now();
    ASSERT_TRUE(t.sim->run(2'000'000'000));
    EXPECT_GE(secondsSince(start), 0.199);
    // Slower than real time is allowed too: 0.5 simulated seconds per wall second.
    TwoProbes slow;
    slow.sim->timeKeeper().setSpeed({SpeedMode::Accelerated, 0.5});
    const auto slowStart = Clock::now();
    ASSERT_TRUE(slow.sim->run(100'000'000));
    EXPECT_GE(secondsSince(slowStart), 0.199);
}

TEST(TimeModes, RealTimeCountsOverruns) {
    Simulator sim;
    struct Slow : Model {
        using Model::Model;
        void publish(Publisher& p) override {
            p.entryPoint(
                "Work", [] { std::this_thread::sleep_for(std::chrono::milliseconds(25)); },
                "takes longer than its period");
        }
    };
    sim.addModel(std::make_unique<Slow>("S"));
    sim.configure();
    sim.connect();
    auto& task = sim.scheduler().addTask("Main", {sim.findEntryPoint("S.Work")});
    sim.scheduler().schedule(task, 0, 10'000'000, -1);
    sim.initialise();
    sim.timeKeeper().setSpeed({SpeedMode::RealTime, 1.0});
    ASSERT_TRUE(sim.run(100'000'000));
    EXPECT_GE(sim.overruns(), 5u);
    TwoProbes afap;
    ASSERT_TRUE(afap.sim->run(10'000'000'000));
    EXPECT_EQ(afap.sim->overruns(), 0u);  // AFAP has no deadlines
}

// A worker thread runs the loop; another thread runs, holds, steps and steers it.
TEST(TimeModes, HoldRunStepAndSteerFromAnotherThread) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    std::atomic<Nanoseconds> lastInstant{-1};
    sim.addInstantObserver([&](Nanoseconds time) { lastInstant = time; });
    sim.timeKeeper().setSpeed({SpeedMode::Accelerated, 100.0});
    std::thread worker([&] { EXPECT_TRUE(sim.serve()); });

    auto waitFor = [](auto predicate) {
        const auto deadline = Clock::now() + std::chrono::seconds(20);
        while (!predicate() && Clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return predicate();
    };
    EXPECT_EQ(lastInstant.load(), -1);  // held at first
    sim.post(ControlCommand{RunRequest::Run, std::nullopt});
    ASSERT_TRUE(waitFor([&] { return lastInstant.load() >= 1'000'000'000; }));

    sim.post(ControlCommand{RunRequest::Hold, std::nullopt});
    ASSERT_TRUE(waitFor([&] { return sim.state() == SimulatorState::Standby; }));
    const Nanoseconds heldAt = lastInstant.load();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(lastInstant.load(), heldAt);  // held means held

    // A steering command while held: applied, journaled at the next instant's time.
    auto result = sim.post(SteeringCommand{SteeringAction::Force, "B.U_Input", lit("42")});
    EXPECT_TRUE(result.get());

    sim.post(ControlCommand{RunRequest::Step, std::nullopt});
    ASSERT_TRUE(waitFor([&] { return lastInstant.load() == heldAt + 100'000'000; }));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(lastInstant.load(), heldAt + 100'000'000);  // one instant only

    sim.post(ControlCommand{RunRequest::Exit, std::nullopt});
    worker.join();
    EXPECT_EQ(t.b->seenInput, 42.0);
    ASSERT_EQ(sim.journal().size(), 1u);
    EXPECT_EQ(sim.journal()[0].time, heldAt + 100'000'000);
}

}  // namespace leme

namespace leme {

// A worker loop survives a model failure: it holds, says why in the log, and still obeys.
TEST(TimeModes, ServeHoldsOnAFailureAndKeepsServing) {
    Simulator sim;
    struct Fragile : Model {
        using Model::Model;
        bool broken = true;
        int runs = 0;
        void publish(Publisher& p) override {
            p.field("P_Broken", broken, {.kind = FieldKind::Parameter});
            p.entryPoint(
                "Step",
                [this] {
                    if (broken) throw std::runtime_error("broken");
                    ++runs;
                },
                "fails while broken");
        }
    };
    auto& model = static_cast<Fragile&>(sim.addModel(std::make_unique<Fragile>("F")));
    sim.configure();
    sim.connect();
    sim.scheduler().schedule(sim.scheduler().addTask("Main", {sim.findEntryPoint("F.Step")}), 0,
                             100'000'000, -1);
    sim.initialise();
    std::thread worker([&] { sim.serve(); });
    sim.post(ControlCommand{RunRequest::Run, std::nullopt});
    auto failureLogged = [&] {
        for (const auto& e : sim.logger().entriesAfter(0)) {
            if (e.level == LogLevel::Error && e.message.find("broken") != std::string::npos) {
                return true;
            }
        }
        return false;
    };
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    while (!failureLogged() && Clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_TRUE(failureLogged());
    EXPECT_EQ(sim.state(), SimulatorState::Standby);  // held, not gone
    // Still served: a steering command is answered, and the run resumes once repaired.
    EXPECT_TRUE(sim.post(SteeringCommand{SteeringAction::Set, "F.P_Broken", lit("false")}).get());
    sim.post(ControlCommand{RunRequest::Step, std::nullopt});
    auto done = sim.post([](Simulator&) { return Result::success(); });
    EXPECT_EQ(done.wait_for(std::chrono::seconds(20)), std::future_status::ready);
    sim.post(ControlCommand{RunRequest::Exit, std::nullopt});
    worker.join();
    EXPECT_GE(model.runs, 1);
}

}  // namespace leme
