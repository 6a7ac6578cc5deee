// Sessions: recording, exact seeks, playback both ways, branching, and determinism: a straight
// run, a run restored from a snapshot, and a branch replayed from its journal give bit-identical
// state at every common step.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <map>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/session_branch.h"
#include "kernel/session_history.h"
#include "kernel/session_recorder.h"
#include "kernel/snapshot_file.h"
#include "models/register_models.h"

namespace leme {

namespace {

namespace fs = std::filesystem;

const ModelRegistry& registry() {
    static ModelRegistry r = [] {
        ModelRegistry reg;
        models::registerAllModels(reg);
        return reg;
    }();
    return r;
}

std::unique_ptr<Simulator> load(const std::string& scenario) {
    LoadedScenario loaded = loadScenario(scenario, registry());
    EXPECT_TRUE(loaded.errors.empty()) << (loaded.errors.empty() ? "" : loaded.errors[0]);
    return std::move(loaded.simulator);
}

// FNV-1a over every field's memory and every element readers see: the "state hash".
std::uint64_t stateHash(const Simulator& sim) {
    std::uint64_t h = 1469598103934665603ULL;
    auto mix = [&](const std::byte* p, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            h ^= static_cast<std::uint8_t>(p[i]);
            h *= 1099511628211ULL;
        }
    };
    for (const Field* f : sim.fields()) {
        mix(f->data(), f->byteSize());
        for (std::size_t i = 0; i < f->count(); ++i) {
            mix(f->effectiveElement(i), elementSize(f->elementKind()));
        }
    }
    return h;
}

using HashTrace = std::map<Nanoseconds, std::uint64_t>;

void traceHashes(Simulator& sim, HashTrace& trace) {
    sim.addInstantObserver([&sim, &trace](Nanoseconds t) { trace[t] = stateHash(sim); });
}

fs::path freshDir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("leme-session-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(dir);
    return dir;
}

constexpr Nanoseconds kSecond = kNanosecondsPerSecond;
const std::string kScenario = LEME_SOURCE_DIR "/scenarios/testing";

// A run with steering along the way, as a user would do it.
void steeredRun(Simulator& sim, Nanoseconds until) {
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "Spring.Osc_P_Mass", *parseLiteral("2")}));
    ASSERT_TRUE(sim.run(30 * kSecond));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "Spring.Osc_U_Force", *parseLiteral("1.5")}));
    ASSERT_TRUE(
        sim.execute({SteeringAction::Set, "Body.Spin_P_Rate_B", *parseLiteral("[0.1,0.2,0]")}));
    ASSERT_TRUE(sim.run(75 * kSecond + 50'000'000));
    ASSERT_TRUE(sim.execute({SteeringAction::Unforce, "Spring.Osc_U_Force", {}}));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "Chain/G1.Gain_Y_Output", *parseLiteral("4")}));
    ASSERT_TRUE(sim.run(until));
}

}  // namespace

TEST(Determinism, StraightRestoredAndReplayedRunsAgreeAtEveryStep) {
    auto straight = load(kScenario);
    HashTrace straightTrace;
    traceHashes(*straight, straightTrace);
    std::vector<std::byte> snapshot;
    straight->addInstantObserver([&](Nanoseconds t) {
        if (t == 50 * kSecond) snapshot = encodeSnapshot(*straight);
    });
    steeredRun(*straight, 150 * kSecond);
    ASSERT_EQ(straightTrace.size(), 1501u);

    // Restored from the snapshot at 50 s, then the rest of the journal.
    auto restored = load(kScenario);
    ASSERT_TRUE(restoreSnapshot(*restored, snapshot, "t50"));
    std::vector<JournalEntry> rest;
    for (const auto& e : straight->journal()) {
        if (e.time > 50 * kSecond) rest.push_back(e);
    }
    restored->scheduleJournal(rest);
    HashTrace restoredTrace;
    traceHashes(*restored, restoredTrace);
    ASSERT_TRUE(restored->run(150 * kSecond));
    ASSERT_EQ(restoredTrace.size(), 1000u);
    for (const auto& [t, h] : restoredTrace) EXPECT_EQ(h, straightTrace.at(t)) << "t=" << t;

    // Replayed from the journal alone, from the start.
    auto replayed = load(kScenario);
    replayed->scheduleJournal(straight->journal());
    HashTrace replayedTrace;
    traceHashes(*replayed, replayedTrace);
    ASSERT_TRUE(replayed->run(150 * kSecond));
    EXPECT_EQ(replayedTrace, straightTrace);
}

// The same on the baseline spacecraft, with steering that reaches the dynamics state, a sensor's
// health, a noise seed and the albedo grid (rebuilt live) along the way.
TEST(Determinism, TheBaselineAgreesAtEveryStep) {
    const std::string baseline = LEME_SOURCE_DIR "/scenarios/baseline";
    const std::string tenDegrees = "0.17453292519943295";
    auto steer = [&](Simulator& sim) {
        ASSERT_TRUE(sim.execute(
            {SteeringAction::Set, "Albedo.Albedo_P_LatResolution", *parseLiteral(tenDegrees)}));
        ASSERT_TRUE(sim.execute(
            {SteeringAction::Set, "Albedo.Albedo_P_LonResolution", *parseLiteral(tenDegrees)}));
        ASSERT_TRUE(sim.run(10 * kSecond));
        ASSERT_TRUE(sim.execute({SteeringAction::Set, "SCDynamics.SCDyn_Y_Rate_B",
                                 *parseLiteral("[0.01,-0.02,0.005]")}));
        ASSERT_TRUE(
            sim.execute({SteeringAction::Force, "STR.STR_Y_Valid", *parseLiteral("false")}));
        ASSERT_TRUE(sim.run(25 * kSecond));
        ASSERT_TRUE(sim.execute({SteeringAction::Set, "Albedo.Albedo_P_LonResolution",
                                 *parseLiteral("0.08726646259971647")}));
        ASSERT_TRUE(sim.execute({SteeringAction::Set, "MGM.MGM_P_Seed", *parseLiteral("99")}));
        ASSERT_TRUE(sim.run(45 * kSecond));
        ASSERT_TRUE(sim.execute({SteeringAction::Unforce, "STR.STR_Y_Valid", {}}));
        ASSERT_TRUE(sim.run(60 * kSecond));
    };
    auto straight = load(baseline);
    HashTrace straightTrace;
    traceHashes(*straight, straightTrace);
    std::vector<std::byte> snapshot;
    straight->addInstantObserver([&](Nanoseconds t) {
        if (t == 30 * kSecond) snapshot = encodeSnapshot(*straight);
    });
    steer(*straight);
    ASSERT_EQ(straightTrace.size(), 601u);

    auto restored = load(baseline);
    ASSERT_TRUE(restoreSnapshot(*restored, snapshot, "t30"));
    std::vector<JournalEntry> rest;
    for (const auto& e : straight->journal()) {
        if (e.time > 30 * kSecond) rest.push_back(e);
    }
    restored->scheduleJournal(rest);
    HashTrace restoredTrace;
    traceHashes(*restored, restoredTrace);
    ASSERT_TRUE(restored->run(60 * kSecond));
    ASSERT_EQ(restoredTrace.size(), 300u);
    for (const auto& [t, h] : restoredTrace) EXPECT_EQ(h, straightTrace.at(t)) << "t=" << t;

    auto replayed = load(baseline);
    replayed->scheduleJournal(straight->journal());
    HashTrace replayedTrace;
    traceHashes(*replayed, replayedTrace);
    ASSERT_TRUE(replayed->run(60 * kSecond));
    EXPECT_EQ(replayedTrace, straightTrace);
}

TEST(Sessions, SeeksReadBackExactlyAndPlaybackGoesBothWays) {
    const fs::path dir = freshDir("seek");
    auto sim = load(kScenario);
    Session session;
    ASSERT_TRUE(Session::create(dir.string(), kScenario, std::nullopt, sim->identity(), session));
    SessionRecorder recorder(*sim, session, {"0", "", 0, 0, "straight"}, 20 * kSecond);
    ASSERT_TRUE(recorder.start());
    std::map<Nanoseconds, std::string> live;  // the spring's position bytes at every step
    const Field* position = sim->findField("Spring.Osc_Y_Position");
    sim->addInstantObserver([&](Nanoseconds t) {
        live[t] = std::string(reinterpret_cast<const char*>(position->data()), 8);
    });
    steeredRun(*sim, 200 * kSecond);
    ASSERT_TRUE(recorder.finish());

    Session reopened;
    ASSERT_TRUE(Session::open(dir.string(), reopened));
    ASSERT_EQ(reopened.nodes().size(), 1u);
    EXPECT_EQ(reopened.nodes()[0].end, 200 * kSecond);
    SessionHistory history;
    ASSERT_TRUE(history.open(reopened, "0"));
    EXPECT_EQ(history.firstTime(), 0);
    EXPECT_EQ(history.lastTime(), 200 * kSecond);

    auto viewer = load(kScenario);
    Playback playback(*viewer, history);
    const Field* shown = viewer->findField("Spring.Osc_Y_Position");
    for (Nanoseconds t :
         {0LL, 100'000'000LL, 33'300'000'000LL, 99'900'000'000LL, 200'000'000'000LL}) {
        ASSERT_TRUE(playback.seek(t));
        EXPECT_EQ(std::memcmp(shown->data(), live.at(t).data(), 8), 0) << t;
    }
    ASSERT_TRUE(playback.seek(12'345'678'901));  // between frames: the frame before
    EXPECT_EQ(std::memcmp(shown->data(), live.at(12'300'000'000).data(), 8), 0);
    // Backward at 10x: 1 s of wall goes back 10 s.
    ASSERT_TRUE(playback.seek(100 * kSecond));
    playback.setFactor(-10);
    EXPECT_TRUE(playback.advance(1.0));
    EXPECT_EQ(playback.time(), 90 * kSecond);
    EXPECT_EQ(std::memcmp(shown->data(), live.at(90 * kSecond).data(), 8), 0);
    EXPECT_FALSE(playback.advance(100.0));  // clamps at the start
    EXPECT_EQ(playback.time(), 0);
    EXPECT_EQ(history.nextFrameTime(0), 100'000'000);
    EXPECT_EQ(history.previousFrameTime(100'000'000), 0);
}

// A branch with no new commands reproduces its parent's frames exactly; one with a command
// diverges from its branch time on, and the tree composes both.
TEST(Sessions, BranchesReplayTheirParentExactlyThenDiverge) {
    const fs::path dir = freshDir("branch");
    auto sim = load(kScenario);
    Session session;
    ASSERT_TRUE(Session::create(dir.string(), kScenario, std::nullopt, sim->identity(), session));
    {
        SessionRecorder recorder(*sim, session, {"0", "", 0, 0, "root"}, 20 * kSecond);
        ASSERT_TRUE(recorder.start());
        steeredRun(*sim, 120 * kSecond);
        ASSERT_TRUE(recorder.finish());
    }
    const SessionNode root = *session.find("0");

    // Branch at 85 s (after a keyframe at 80 s and commands at 75.1 s).
    auto same = load(kScenario);
    ASSERT_TRUE(prepareBranch(session, root, 85 * kSecond, *same));
    SessionNode child{session.nextChildId("0"), "0", 85 * kSecond, 85 * kSecond, "same"};
    EXPECT_EQ(child.id, "0.1");
    {
        SessionRecorder recorder(*same, session, child, 20 * kSecond);
        ASSERT_TRUE(recorder.start());
        ASSERT_TRUE(same->run(120 * kSecond));
        ASSERT_TRUE(recorder.finish());
    }
    auto different = load(kScenario);
    ASSERT_TRUE(prepareBranch(session, root, 85 * kSecond, *different));
    ASSERT_TRUE(
        different->execute({SteeringAction::Set, "Spring.Osc_Y_Velocity", *parseLiteral("5")}));
    SessionNode other{session.nextChildId("0"), "0", 85 * kSecond, 85 * kSecond, "kicked"};
    EXPECT_EQ(other.id, "0.2");
    {
        SessionRecorder recorder(*different, session, other, 20 * kSecond);
        ASSERT_TRUE(recorder.start());
        ASSERT_TRUE(different->run(120 * kSecond));
        ASSERT_TRUE(recorder.finish());
    }
    // And a grandchild of 0.2, from its own time.
    auto grand = load(kScenario);
    ASSERT_TRUE(prepareBranch(session, *session.find("0.2"), 100 * kSecond, *grand));
    EXPECT_EQ(session.nextChildId("0.2"), "0.2.1");

    SessionHistory parent, copy, kicked;
    ASSERT_TRUE(parent.open(session, "0"));
    ASSERT_TRUE(copy.open(session, "0.1"));
    ASSERT_TRUE(kicked.open(session, "0.2"));
    std::vector<std::vector<std::byte>> a, b;
    parent.forEach([&](const std::byte* f) { a.emplace_back(f, f + 40); });
    copy.forEach([&](const std::byte* f) { b.emplace_back(f, f + 40); });
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a, b);  // composed 0.1 == 0 bit for bit
    const auto before = kicked.frameAt(85 * kSecond), parentBefore = parent.frameAt(85 * kSecond);
    EXPECT_EQ(*before, *parentBefore);
    EXPECT_NE(*kicked.frameAt(86 * kSecond), *parent.frameAt(86 * kSecond));

    // The grandchild's state at 100 s is 0.2's at 100 s.
    auto at100 = kicked.frameAt(100 * kSecond);
    const Field* position = grand->findField("Spring.Osc_Y_Position");
    std::vector<std::string> recorded;
    ASSERT_TRUE(session.recordedFields("0.2", recorded));
    std::size_t offset = sizeof(Nanoseconds);
    for (const auto& path : recorded) {
        if (path == position->path()) break;
        offset += grand->findField(path)->byteSize();
    }
    EXPECT_EQ(std::memcmp(position->data(), at100->data() + offset, 8), 0);
}

TEST(Sessions, ABranchOutsideItsParentIsRefused) {
    const fs::path dir = freshDir("refuse");
    auto sim = load(kScenario);
    Session session;
    ASSERT_TRUE(Session::create(dir.string(), kScenario, std::nullopt, sim->identity(), session));
    SessionRecorder recorder(*sim, session, {"0", "", 0, 0, "root"});
    ASSERT_TRUE(recorder.start());
    ASSERT_TRUE(sim->run(10 * kSecond));
    ASSERT_TRUE(recorder.finish());
    auto fresh = load(kScenario);
    Result r = prepareBranch(session, *session.find("0"), 11 * kSecond, *fresh);
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("outside node 0"), std::string::npos);
    EXPECT_FALSE(Session::create(dir.string(), kScenario, std::nullopt, 0, session));  // not empty
}

}  // namespace leme
