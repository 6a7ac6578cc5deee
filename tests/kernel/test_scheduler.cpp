#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "kernel/time_keeper.h"
#include "tests/test_support.h"

namespace leme {

namespace {

// Records the simulation time and its name at each call, into a shared trace.
class Tracer : public Model {
  public:
    Tracer(std::string name, std::vector<std::string>* trace) : Model(name), trace_(trace) {}
    void publish(Publisher& p) override {
        p.entryPoint(
            "Tick", [this] { tick(); }, "trace");
    }
    void tick() {
        const Nanoseconds now = time().simulationTime();
        if (count > 0 && now - last != expectedPeriod) ++irregular;
        last = now;
        ++count;
        if (trace_) trace_->push_back(name() + "@" + formatSeconds(now));
    }
    Nanoseconds expectedPeriod = 0;
    Nanoseconds last = 0;
    std::int64_t count = 0;
    std::int64_t irregular = 0;

  private:
    std::vector<std::string>* trace_;
};

struct Fixture {
    Simulator sim;
    std::vector<std::string> trace;
    Tracer* add(const std::string& name, bool traced = true) {
        return static_cast<Tracer*>(
            &sim.addModel(std::make_unique<Tracer>(name, traced ? &trace : nullptr)));
    }
    void ready() {
        sim.configure();
        sim.connect();
    }
    Task& task(const std::string& name, std::vector<std::string> entries) {
        std::vector<EntryPoint*> eps;
        for (const auto& e : entries) eps.push_back(sim.findEntryPoint(e));
        return sim.scheduler().addTask(name, eps);
    }
};

constexpr Nanoseconds kTenthSecond = 100'000'000;

}  // namespace

// Integer nanoseconds keep 10 Hz exact: after 10^6 steps the time is exactly 10^5 s, every
// interval exactly 0.1 s (summing 0.1 as a double would drift by about 1e-6 s).
TEST(Scheduler, PeriodsStayExactOverAMillionSteps) {
    Fixture f;
    Tracer* t = f.add("T", false);
    t->expectedPeriod = kTenthSecond;
    f.ready();
    f.sim.scheduler().schedule(f.task("Main", {"T.Tick"}), 0, kTenthSecond, -1);
    f.sim.initialise();
    ASSERT_TRUE(f.sim.run(999'999 * kTenthSecond));
    EXPECT_EQ(t->count, 1'000'000);
    EXPECT_EQ(t->irregular, 0);
    EXPECT_EQ(t->last, 99'999'900'000'000);
    EXPECT_EQ(f.sim.simulationTime(), 99'999'900'000'000);
}

TEST(Scheduler, SameTimeRunsInScheduleOrderAndTaskOrder) {
    Fixture f;
    f.add("A");
    f.add("B");
    f.add("C");
    f.ready();
    f.sim.scheduler().schedule(f.task("Second", {"C.Tick"}), 0, kTenthSecond, -1);
    f.sim.scheduler().schedule(f.task("First", {"B.Tick", "A.Tick"}), 0, 2 * kTenthSecond, -1);
    f.sim.initialise();
    ASSERT_TRUE(f.sim.run(2 * kTenthSecond));
    const std::vector<std::string> expected = {"C@0",   "B@0",   "A@0",  "C@0.1",
                                               "C@0.2", "B@0.2", "A@0.2"};
    EXPECT_EQ(f.trace, expected);
}

TEST(Scheduler, OffsetsAndRepeatCounts) {
    Fixture f;
    f.add("A");
    f.add("B");
    f.ready();
    f.sim.scheduler().schedule(f.task("Late", {"A.Tick"}), 250'000'000, 500'000'000, -1);
    f.sim.scheduler().schedule(f.task("Thrice", {"B.Tick"}), 0, 300'000'000, 2);
    f.sim.initialise();
    ASSERT_TRUE(f.sim.run(2'000'000'000));
    const std::vector<std::string> expected = {"B@0",    "A@0.25", "B@0.3", "B@0.6",
                                               "A@0.75", "A@1.25", "A@1.75"};
    EXPECT_EQ(f.trace, expected);
    EXPECT_EQ(f.sim.simulationTime(), 2'000'000'000);
}

TEST(Scheduler, StepRunsOneInstantThenHolds) {
    Fixture f;
    f.add("A");
    f.ready();
    f.sim.scheduler().schedule(f.task("Main", {"A.Tick"}), 0, kTenthSecond, -1);
    f.sim.initialise();
    ASSERT_TRUE(f.sim.step());
    ASSERT_TRUE(f.sim.step());
    EXPECT_EQ(f.trace, (std::vector<std::string>{"A@0", "A@0.1"}));
    EXPECT_EQ(f.sim.simulationTime(), kTenthSecond);
    EXPECT_EQ(f.sim.state(), SimulatorState::Standby);
}

TEST(Scheduler, RescheduleChangesThePeriod) {
    Fixture f;
    Tracer* a = f.add("A");
    f.ready();
    const EventId id = f.sim.scheduler().schedule(f.task("Main", {"A.Tick"}), 0, kTenthSecond, -1);
    f.sim.initialise();
    ASSERT_TRUE(f.sim.run(kTenthSecond));
    ASSERT_TRUE(f.sim.scheduler().reschedule(id, 500'000'000, 400'000'000));
    ASSERT_TRUE(f.sim.run(1'000'000'000));
    EXPECT_EQ(f.trace, (std::vector<std::string>{"A@0", "A@0.1", "A@0.5", "A@0.9"}));
    EXPECT_EQ(a->count, 4);
    EXPECT_FALSE(f.sim.scheduler().reschedule(id, 0, 0));  // a repeating event needs a period
}

// The processing time of a task is wall time around its entry points: a task whose entry point
// waits 2 ms of steady clock takes at least that long each run (a lower bound the clock
// guarantees; the upper end depends on the machine and is not asserted).
TEST(Scheduler, MeasuresTheProcessingTimeOfEachTask) {
    Fixture f;
    struct Slow : Model {
        using Model::Model;
        void publish(Publisher& p) override {
            p.entryPoint(
                "Work",
                [] {
                    const auto until =
                        std::chrono::steady_clock::now() + std::chrono::milliseconds(2);
                    while (std::chrono::steady_clock::now() < until) {
                    }
                },
                "busy for 2 ms");
        }
    };
    f.sim.addModel(std::make_unique<Slow>("S"));
    f.add("Quick", false);
    f.ready();
    Task& slow = f.task("Slow", {"S.Work"});
    Task& quick = f.task("Quick", {"Quick.Tick"});
    f.sim.scheduler().schedule(slow, 0, kTenthSecond, -1);
    f.sim.scheduler().schedule(quick, 0, kTenthSecond, -1);
    f.sim.initialise();
    ASSERT_TRUE(f.sim.run(4 * kTenthSecond));
    EXPECT_EQ(slow.timing.runs, 5u);
    EXPECT_GE(slow.timing.lastNs, 2'000'000);
    EXPECT_GE(slow.timing.maxNs, slow.timing.lastNs);
    EXPECT_GE(slow.timing.totalNs, 5 * 2'000'000);
    EXPECT_GE(slow.timing.meanNs(), 2e6);
    EXPECT_EQ(quick.timing.runs, 5u);
    EXPECT_LT(quick.timing.meanNs(), slow.timing.meanNs());
}

TEST(Scheduler, AnEntryPointThatThrowsHoldsTheSimulationAndSaysWhere) {
    Fixture f;
    struct Faulty : Model {
        using Model::Model;
        void publish(Publisher& p) override {
            p.entryPoint(
                "Explode", [] { throw std::runtime_error("boom"); }, "fails");
        }
    };
    f.sim.addModel(std::make_unique<Faulty>("F"));
    f.ready();
    f.sim.scheduler().schedule(f.task("Main", {"F.Explode"}), kTenthSecond, kTenthSecond, -1);
    f.sim.initialise();
    Result r = f.sim.run(1'000'000'000);
    EXPECT_FALSE(r);
    EXPECT_EQ(r.message, "at t=0.1 s: F.Explode: boom");
    EXPECT_EQ(f.sim.state(), SimulatorState::Standby);
}

}  // namespace leme
