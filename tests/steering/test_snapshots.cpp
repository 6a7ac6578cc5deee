// Snapshots: complete state round trips, and refusal of damaged or foreign files with the running
// simulation untouched.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kernel/snapshot_file.h"
#include "tests/test_support.h"

namespace leme {

using testing::lit;
using testing::TwoProbes;

namespace {

namespace fs = std::filesystem;

// What readers see and what is in memory, for every field: equal means identical state.
std::string stateBytes(const Simulator& sim) {
    std::string bytes = formatSeconds(sim.simulationTime());
    for (const Field* f : sim.fields()) {
        bytes.append(reinterpret_cast<const char*>(f->data()), f->byteSize());
        for (std::size_t i = 0; i < f->count(); ++i)
            bytes += f->elementText(i) + (f->isForced(i) ? "!" : "");
    }
    return bytes;
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("leme-snap-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

// A probe whose private state (a counter and a random generator) lives outside its fields.
class NoisyProbe : public testing::Probe {
  public:
    using Probe::Probe;
    void publish(Publisher& p) override {
        Probe::publish(p);
        p.entryPoint(
            "Noise",
            [this] {
                output = std::uniform_real_distribution<>(0, 1)(engine);
                ++calls;
            },
            "draw a number");
    }
    void store(StateWriter& w) const override {
        w.write(calls);
        w.writeEngine(engine);
    }
    void restore(StateReader& r) override {
        r.read(calls);
        r.readEngine(engine);
    }
    std::mt19937_64 engine{42};
    std::int64_t calls = 0;
};

struct NoisySim {
    std::unique_ptr<Simulator> sim = std::make_unique<Simulator>();
    NoisyProbe* probe;
    NoisySim() {
        probe = static_cast<NoisyProbe*>(&sim->addModel(std::make_unique<NoisyProbe>("N")));
        sim->configure();
        sim->connect();
        sim->scheduler().schedule(sim->scheduler().addTask("Main", {sim->findEntryPoint("N.Noise"),
                                                                    sim->findEntryPoint("N.Step")}),
                                  0, 100'000'000, -1);
        sim->initialise();
    }
};

}  // namespace

// Everything comes back: every field type, forcings per element, adapters, breakpoints, the
// scheduler's queue, time, model-private state and random generators; and the run continues
// bit for bit as if never interrupted.
TEST(Snapshots, RoundTripContinuesBitForBit) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "A.P_Flag", lit("true")}));
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "A.P_Big", lit("-9007199254740993")}));
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "A.P_Mode", lit("Auto")}));
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "A.P_Table", lit("[0.1,0.2,0.3,0.4]")}));
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "A.Y_Quaternion", lit("[0,0.6,0,0.8]")}));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "A.P_Table[1]", lit("-1")}));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "B.U_Vector[0]", lit("7")}));
    ASSERT_TRUE(sim.addAdapter({.name = "Fine", .target = "A.U_Input", .scale = 0.5}));
    BreakRule rule;
    std::string error;
    ASSERT_TRUE(parseBreakRule("B.Y_Output > 1e9", rule, error));
    ASSERT_TRUE(sim.breakpoints().add({"never", {rule}, false, true}, sim));
    ASSERT_TRUE(sim.run(1'000'000'000));
    const std::vector<std::byte> snapshot = encodeSnapshot(sim);
    const std::string atOne = stateBytes(sim);

    ASSERT_TRUE(sim.execute({SteeringAction::Set, "@Fine", lit("3")}));
    ASSERT_TRUE(sim.run(2'000'000'000));
    const std::string atTwo = stateBytes(sim);
    const auto journalAtTwo = formatJournal(sim.journal());

    ASSERT_TRUE(restoreSnapshot(sim, snapshot, "mem"));
    EXPECT_EQ(stateBytes(sim), atOne);
    EXPECT_EQ(sim.simulationTime(), 1'000'000'000);
    EXPECT_TRUE(sim.findField("A.P_Table")->isForced(1));
    EXPECT_FALSE(sim.findField("A.P_Table")->isForced(0));
    ASSERT_TRUE(sim.findAdapter("Fine"));
    EXPECT_EQ(sim.breakpoints().all().size(), 1u);
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "@Fine", lit("3")}));
    ASSERT_TRUE(sim.run(2'000'000'000));
    EXPECT_EQ(stateBytes(sim), atTwo);
    EXPECT_EQ(formatJournal(sim.journal()), journalAtTwo);
    // Unforce after restore gives back the value from before the force (saved with it).
    ASSERT_TRUE(sim.execute({SteeringAction::Unforce, "A.P_Table", {}}));
    EXPECT_EQ(sim.findField("A.P_Table")->valueText(), "[0.1,0.2,0.3,0.4]");
}

TEST(Snapshots, RandomGeneratorsAndPrivateStateResume) {
    NoisySim straight;
    ASSERT_TRUE(straight.sim->run(5'000'000'000));
    NoisySim interrupted;
    ASSERT_TRUE(interrupted.sim->run(2'000'000'000));
    const auto snapshot = encodeSnapshot(*interrupted.sim);
    NoisySim resumed;
    ASSERT_TRUE(restoreSnapshot(*resumed.sim, snapshot, "mem"));
    ASSERT_TRUE(resumed.sim->run(5'000'000'000));
    EXPECT_EQ(resumed.probe->output, straight.probe->output);
    EXPECT_EQ(resumed.probe->calls, straight.probe->calls);
    EXPECT_EQ(stateBytes(*resumed.sim), stateBytes(*straight.sim));
}

TEST(Snapshots, FilesAreWrittenAtomicallyAndRestored) {
    TwoProbes t;
    ASSERT_TRUE(t.sim->run(500'000'000));
    const fs::path file = scratch("half.snap");
    ASSERT_TRUE(storeSnapshotFile(*t.sim, file.string()));
    EXPECT_TRUE(fs::exists(file));
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
    const std::string atHalf = stateBytes(*t.sim);
    ASSERT_TRUE(t.sim->run(3'000'000'000));
    ASSERT_TRUE(restoreSnapshotFile(*t.sim, file.string()));
    EXPECT_EQ(stateBytes(*t.sim), atHalf);
}

// Truncated, a flipped byte, a newer format, another scenario, not a snapshot: each refused with
// its reason, and the running simulation keeps exactly its state.
TEST(Snapshots, DamagedOrForeignSnapshotsAreRefusedAndChangeNothing) {
    TwoProbes t;
    ASSERT_TRUE(t.sim->run(1'000'000'000));
    const std::vector<std::byte> good = encodeSnapshot(*t.sim);
    ASSERT_TRUE(t.sim->execute({SteeringAction::Force, "A.P_Ratio", lit("0.125")}));
    ASSERT_TRUE(t.sim->run(2'000'000'000));
    const std::string before = stateBytes(*t.sim);

    auto refused = [&](std::vector<std::byte> bytes, const std::string& expected) {
        Result r = restoreSnapshot(*t.sim, bytes, "x.snap");
        EXPECT_FALSE(r);
        EXPECT_NE(r.message.find(expected), std::string::npos) << r.message;
        EXPECT_EQ(stateBytes(*t.sim), before);
    };
    refused(std::vector<std::byte>(good.begin(), good.begin() + 100), "truncated");
    auto flipped = good;
    flipped[good.size() / 2] ^= std::byte{0x20};
    refused(flipped, "checksum does not match");
    auto newer = good;
    newer[8] = std::byte{9};  // the format version follows the 8-byte magic
    refused(newer, "snapshot format 9 is newer");
    auto notOne = good;
    notOne[0] = std::byte{'X'};
    refused(notOne, "not a Leme snapshot");
    refused({}, "not a Leme snapshot");

    NoisySim other;
    refused(encodeSnapshot(*other.sim), "snapshot of another scenario");
    // The same models and fields wired differently by the scenario are another scenario too:
    // replayed with other links the run would not be the one stored.
    Simulator rewired;
    rewired.addModel(std::make_unique<testing::Probe>("A"));
    rewired.addModel(std::make_unique<testing::Probe>("B"));
    rewired.configure();
    rewired.addLink("A.Y_Output", "B.U_Input");
    rewired.connect();
    auto& task = rewired.scheduler().addTask(
        "Main", {rewired.findEntryPoint("A.Step"), rewired.findEntryPoint("B.Step")});
    rewired.scheduler().schedule(task, 0, 100'000'000, -1);
    rewired.initialise();
    EXPECT_NE(rewired.identity(), t.sim->identity());
    refused(encodeSnapshot(rewired), "snapshot of another scenario");
    EXPECT_FALSE(restoreSnapshotFile(*t.sim, "/nonexistent/file.snap"));
    EXPECT_EQ(stateBytes(*t.sim), before);
}

// A model whose restore fails half-way (its saved state is inconsistent) leaves nothing changed.
TEST(Snapshots, AFailingModelRestoreRollsBack) {
    NoisySim a;
    ASSERT_TRUE(a.sim->run(1'000'000'000));
    StateWriter payload;
    a.sim->storeState(payload);
    // Cut the payload inside the model section: the checksum layer is bypassed on purpose.
    auto bytes = payload.bytes();
    ASSERT_GT(bytes.size(), 40u);
    bytes.erase(bytes.end() - 40, bytes.end());  // (a resize is a grow too, to GCC's -O1 ASan)
    NoisySim b;
    ASSERT_TRUE(b.sim->run(3'000'000'000));
    const std::string before = stateBytes(*b.sim);
    const auto calls = b.probe->calls;
    EXPECT_FALSE(b.sim->restoreState(bytes.data(), bytes.size()));
    EXPECT_EQ(stateBytes(*b.sim), before);
    EXPECT_EQ(b.probe->calls, calls);
}

}  // namespace leme
