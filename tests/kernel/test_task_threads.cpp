// The threaded scheduler (docs/design.md, "Threads"; thesis 6.13): tasks on several threads give
// the bits of the one-thread schedule whatever the assignment, a task waits for the earlier tasks
// it reads from, is read by or shares a model with, entry points of one model run at once only
// when declared independent, and an entry point in parts is summed in a fixed order.

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "kernel/journal.h"
#include "kernel/simulator.h"
#include "kernel/task_conflicts.h"

namespace leme {

namespace {

// y = f(u, own state): a nonlinear recurrence that moves every instant, so any reordering of
// reads and writes shows in the bits; `loops` makes the step long enough for threads to overlap.
class Stage : public Model {
  public:
    using Model::Model;
    void publish(Publisher& p) override {
        p.field("U_In", in, {.kind = FieldKind::Input});
        p.field("Y_Out", out, {.kind = FieldKind::Output});
        p.field("Y_State", state, {.kind = FieldKind::Output});
        p.entryPoint(
            "Step", [this] { step(); }, "y = f(u, state)");
    }
    void step() {
        double x = state;  // work, so that threads overlap
        for (int i = 0; i < loops; ++i) x = std::sin(x + in) * 1.5 + 0.25;
        state = state * 1.01 + in + 1e-3 * x;  // moves every instant
        out = std::sin(state) + 0.5 * in;
    }
    double in = 0.1, out = 0.0, state = 0.3;
    int loops = 2000;
};

// Two entry points on one memory; they report whether they ever ran at the same time.
class Shared : public Model {
  public:
    Shared(std::string name, bool independent)
        : Model(std::move(name)), independent_(independent) {}
    void publish(Publisher& p) override {
        p.entryPoint(
            "A", [this] { run(); }, "one half");
        p.entryPoint(
            "B", [this] { run(); }, "the other half");
        if (independent_) p.independent({"A", "B"});
    }
    void run() {
        if (inside.fetch_add(1) > 0) overlapped = true;
        // Long enough that two threads running it at once meet inside (up to 0.3 s).
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
        while (!overlapped && std::chrono::steady_clock::now() < until) std::this_thread::yield();
        inside.fetch_sub(1);
    }
    std::atomic<int> inside{0};
    std::atomic<bool> overlapped{false};

  private:
    bool independent_;
};

// Sum of sin(k) over k < 60000 in 12 parts, combined in order: the bits depend on the parts,
// not on which thread ran them.
class Parted : public Model {
  public:
    using Model::Model;
    void publish(Publisher& p) override {
        p.field("Y_Sum", sum, {.kind = FieldKind::Output});
        p.entryPoint(
            "Sum", [this] { partial.assign(12, 0.0); }, [] { return std::size_t{12}; },
            [this](std::size_t part) {
                threads[part] = std::this_thread::get_id();
                for (int k = int(part) * 5000; k < int(part + 1) * 5000; ++k) {
                    partial[part] += std::sin(double(k)) * offset;
                }
            },
            [this] {
                sum = 0.0;
                for (double s : partial) sum += s;
                offset += 1e-3;
            },
            "sum in parts");
    }
    double sum = 0.0, offset = 1.0;
    std::vector<double> partial;
    std::array<std::thread::id, 12> threads{};
};

class Thrower : public Model {
  public:
    using Model::Model;
    void publish(Publisher& p) override {
        p.entryPoint(
            "Fail", [] { throw std::runtime_error("no sensor"); }, "fails");
    }
};

// A chain A -> B -> C and D -> E, F alone, and a back edge E.Y_Out -> A.U_In (read by the
// earlier task: the previous instant's value), each a task at 10 Hz; S, first, alone and slow.
struct Chain {
    Simulator sim;
    std::vector<std::string> names = {"S", "A", "B", "C", "D", "E", "F"};
    Chain() {
        for (const auto& n : names) sim.addModel(std::make_unique<Stage>(n));
        static_cast<Stage*>(sim.findModel("S"))->loops = 20000;
        sim.configure();
        for (auto [from, to] : std::vector<std::pair<std::string, std::string>>{
                 {"A", "B"}, {"B", "C"}, {"D", "E"}, {"E", "A"}}) {
            EXPECT_TRUE(sim.addLink(from + ".Y_Out", to + ".U_In"));
        }
        sim.connect();
        for (const auto& n : names) {
            Task& t = sim.scheduler().addTask(n, {sim.findEntryPoint(n + ".Step")});
            sim.scheduler().schedule(t, 0, 100'000'000, -1);
        }
        sim.initialise();
    }
    Task& task(const std::string& name) { return *sim.scheduler().findTask(name); }
    std::string bytes() const {
        std::string out;
        for (const Field* f : sim.fields()) {
            out.append(reinterpret_cast<const char*>(f->data()), f->byteSize());
        }
        return out;
    }
};

}  // namespace

// The rule of docs/design.md: B reads A (A -> B), A reads E (E -> A: E must not overwrite what A
// has not yet read), and F shares nothing.
TEST(TaskThreads, ATaskWaitsForWhatItReadsAndWhatReadsIt) {
    Chain c;
    TaskConflicts conflicts;
    EXPECT_TRUE(conflicts.conflict(c.task("A"), c.task("B")));
    EXPECT_TRUE(conflicts.conflict(c.task("A"), c.task("E")));   // E writes what A read
    EXPECT_FALSE(conflicts.conflict(c.task("A"), c.task("C")));  // C reads B, not A
    EXPECT_FALSE(conflicts.conflict(c.task("A"), c.task("D")));
    for (const char* other : {"A", "B", "C", "D", "E"}) {
        EXPECT_FALSE(conflicts.conflict(c.task(other), c.task("F"))) << other;
    }
    // A link made while running is followed once the scheduler hears of it.
    ASSERT_TRUE(c.sim.execute({SteeringAction::Unlink, "C.U_In", {}}));
    ASSERT_TRUE(
        c.sim.execute({.action = SteeringAction::Link, .target = "C.U_In", .source = "F.Y_Out"}));
    TaskConflicts again;
    EXPECT_TRUE(again.conflict(c.task("C"), c.task("F")));
    EXPECT_FALSE(again.conflict(c.task("B"), c.task("C")));
}

// The bits of the one-thread run, with 2, 3 and 4 threads and random assignments changed every
// few instants (and the links rewired half-way), against the same commands on one thread.
TEST(TaskThreads, ResultsAreBitIdenticalWhateverTheAssignmentAndTheThreadCount) {
    auto rewire = [](Chain& c) {
        ASSERT_TRUE(c.sim.execute({SteeringAction::Unlink, "C.U_In", {}}));
        ASSERT_TRUE(c.sim.execute(
            {.action = SteeringAction::Link, .target = "C.U_In", .source = "F.Y_Out"}));
    };
    Chain reference;
    reference.sim.run(1'000'000'000);
    rewire(reference);
    reference.sim.run(2'000'000'000);
    for (std::size_t threads : {2u, 3u, 4u}) {
        Chain c;
        c.sim.scheduler().setThreadCount(threads);
        std::mt19937 random(static_cast<unsigned>(threads));
        for (Nanoseconds t = 0; t <= 2'000'000'000; t += 300'000'000) {
            for (const auto& n : c.names) {
                SteeringCommand assign{SteeringAction::Assign, n, {}};
                // First S and A on thread 1, the rest on 0: E is done long before A reads it,
                // unless A's read holds E back.
                assign.thread = t == 0 ? (n == "S" || n == "A" ? 1 : 0) : random() % threads;
                ASSERT_TRUE(c.sim.execute(assign));
            }
            c.sim.run(t);
            if (t == 900'000'000) {
                c.sim.run(1'000'000'000);
                rewire(c);
            }
        }
        c.sim.run(2'000'000'000);
        EXPECT_EQ(c.sim.scheduler().threadCount(), threads);
        EXPECT_EQ(c.bytes(), reference.bytes()) << threads << " threads";
    }
}

// "assign TASK THREAD" makes the thread it names, journals, reads back, and refuses a thread
// beyond the last.
TEST(TaskThreads, AssignMakesTheThreadAndIsJournaled) {
    Chain c;
    SteeringCommand assign{SteeringAction::Assign, "C", {}};
    assign.thread = 2;
    ASSERT_TRUE(c.sim.execute(assign));
    EXPECT_EQ(c.sim.scheduler().threadCount(), 3u);
    EXPECT_EQ(c.task("C").thread, 2u);
    const std::string text = formatJournal(c.sim.journal());
    std::vector<JournalEntry> back;
    std::string error;
    ASSERT_TRUE(parseJournal(text, "j", back, error)) << error;
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].command.action, SteeringAction::Assign);
    EXPECT_EQ(back[0].command.target, "C");
    EXPECT_EQ(back[0].command.thread, 2u);
    assign.thread = Scheduler::kMaxThreads;
    EXPECT_FALSE(c.sim.execute(assign));
    EXPECT_FALSE(c.sim.execute({SteeringAction::Assign, "Nope", {}}));
    SteeringCommand parsed;
    std::size_t bad = 0;
    EXPECT_FALSE(parseSteeringArguments(SteeringAction::Assign, "C two", parsed, bad, error));
    EXPECT_EQ(bad, 2u);
}

// Two entry points of one model on two threads never run at once; declared independent, they do.
TEST(TaskThreads, EntryPointsOfOneModelRunAtOnceOnlyWhenDeclaredIndependent) {
    for (bool independent : {false, true}) {
        Simulator sim;
        auto& model =
            static_cast<Shared&>(sim.addModel(std::make_unique<Shared>("S", independent)));
        sim.configure();
        sim.connect();
        Task& a = sim.scheduler().addTask("TA", {sim.findEntryPoint("S.A")});
        Task& b = sim.scheduler().addTask("TB", {sim.findEntryPoint("S.B")});
        sim.scheduler().schedule(a, 0, 100'000'000, 0);
        sim.scheduler().schedule(b, 0, 100'000'000, 0);
        sim.initialise();
        ASSERT_TRUE(sim.scheduler().assign(b, 1));
        ASSERT_TRUE(sim.run(0));
        EXPECT_EQ(model.overlapped.load(), independent);
    }
}

// Parts run on whichever threads are free, and the sum has the bits of one thread.
TEST(TaskThreads, AnEntryPointInPartsIsSharedAndSummedInOrder) {
    auto run = [](std::size_t threads, std::set<std::thread::id>* helpers) {
        Simulator sim;
        auto& model = static_cast<Parted&>(sim.addModel(std::make_unique<Parted>("P")));
        sim.configure();
        sim.connect();
        Task& t = sim.scheduler().addTask("Sum", {sim.findEntryPoint("P.Sum")});
        sim.scheduler().schedule(t, 0, 100'000'000, -1);
        sim.initialise();
        sim.scheduler().setThreadCount(threads);
        EXPECT_TRUE(sim.run(1'000'000'000));
        if (helpers) helpers->insert(model.threads.begin(), model.threads.end());
        return model.sum;
    };
    const double one = run(1, nullptr);
    for (std::size_t threads : {2u, 3u}) {
        std::set<std::thread::id> ran;
        const double many = run(threads, &ran);
        EXPECT_EQ(std::memcmp(&one, &many, sizeof one), 0) << threads;
        EXPECT_GE(ran.size(), 1u);
    }
}

// An entry point that throws on a worker thread holds the run with its path, as on one thread.
TEST(TaskThreads, AFailureOnAWorkerIsReportedWithItsEntryPoint) {
    Simulator sim;
    sim.addModel(std::make_unique<Stage>("A"));
    sim.addModel(std::make_unique<Thrower>("T"));
    sim.configure();
    sim.connect();
    Task& a = sim.scheduler().addTask("A", {sim.findEntryPoint("A.Step")});
    Task& t = sim.scheduler().addTask("T", {sim.findEntryPoint("T.Fail")});
    sim.scheduler().schedule(a, 0, 100'000'000, -1);
    sim.scheduler().schedule(t, 0, 100'000'000, -1);
    sim.initialise();
    ASSERT_TRUE(sim.scheduler().assign(t, 1));
    const Result r = sim.run(1'000'000'000);
    ASSERT_FALSE(r);
    EXPECT_NE(r.message.find("T.Fail: no sensor"), std::string::npos) << r.message;
    EXPECT_EQ(sim.state(), SimulatorState::Standby);
}

}  // namespace leme
