// Sessions that record more than the state fields (issue 22: export refused every output): the
// session's field globs (leme-cli run --session-fields) add outputs to the root's frames, the
// frame layout stays described by each node's fields.txt, a branch records what its parent
// records, and a session made without globs (as every session before them) reads as before.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/session_branch.h"
#include "kernel/session_history.h"
#include "kernel/session_recorder.h"
#include "models/register_models.h"

namespace leme {

namespace {

namespace fs = std::filesystem;

constexpr Nanoseconds kSecond = kNanosecondsPerSecond;
const std::string kScenario = LEME_SOURCE_DIR "/scenarios/testing";

const ModelRegistry& registry() {
    static ModelRegistry r = [] {
        ModelRegistry reg;
        models::registerAllModels(reg);
        return reg;
    }();
    return r;
}

std::unique_ptr<Simulator> load() {
    LoadedScenario loaded = loadScenario(kScenario, registry());
    EXPECT_TRUE(loaded.errors.empty()) << (loaded.errors.empty() ? "" : loaded.errors[0]);
    return std::move(loaded.simulator);
}

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() /
                         ("leme-session-fields-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(dir);
    return dir;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> paths(const std::vector<const Field*>& fields) {
    std::vector<std::string> out;
    for (const Field* f : fields) out.push_back(f->path());
    return out;
}

// Where `path` sits in a frame of `recorded`.
std::size_t offsetOf(const Simulator& sim, const std::vector<std::string>& recorded,
                     const std::string& path) {
    std::size_t offset = sizeof(Nanoseconds);
    for (const auto& p : recorded) {
        if (p == path) return offset;
        offset += sim.findField(p)->byteSize();
    }
    ADD_FAILURE() << path << " is not recorded";
    return 0;
}

double doubleAt(const std::vector<std::byte>& frame, std::size_t offset) {
    double v;
    std::memcpy(&v, frame.data() + offset, sizeof v);
    return v;
}

const std::vector<std::string> kGlobs = {"Spring.Osc_Y_Energy", "Ticks.Cnt_Y_Even",
                                         "Chain/*.Gain_Y_Output"};

}  // namespace

TEST(SessionFields, GlobsAddTheirFieldsToTheStateFieldsInTheScenarioOrder) {
    auto sim = load();
    std::vector<const Field*> fields;
    ASSERT_TRUE(SessionRecorder::fieldsToRecord(*sim, kGlobs, fields));
    const auto state = SessionRecorder::recordedFields(*sim);
    EXPECT_EQ(fields.size(), state.size() + 4);
    for (const Field* f : state) {
        EXPECT_NE(std::find(fields.begin(), fields.end(), f), fields.end()) << f->path();
    }
    for (const char* extra : {"Spring.Osc_Y_Energy", "Ticks.Cnt_Y_Even", "Chain/G1.Gain_Y_Output",
                              "Chain/G2.Gain_Y_Output"}) {
        const Field* f = sim->findField(extra);
        ASSERT_NE(f, nullptr) << extra;
        EXPECT_FALSE(f->meta().state) << extra;
        EXPECT_NE(std::find(fields.begin(), fields.end(), f), fields.end()) << extra;
    }
    // In the scenario's order, each once, even when two globs match it.
    std::vector<const Field*> twice;
    ASSERT_TRUE(SessionRecorder::fieldsToRecord(*sim, {"Spring.*", "Spring.Osc_Y_*"}, twice));
    std::vector<const Field*> ordered;
    for (const Field* f : sim->fields()) {
        if (std::find(twice.begin(), twice.end(), f) != twice.end()) ordered.push_back(f);
    }
    EXPECT_EQ(paths(twice), paths(ordered));
    // No globs: the state fields, as sessions always recorded.
    std::vector<const Field*> none;
    ASSERT_TRUE(SessionRecorder::fieldsToRecord(*sim, {}, none));
    EXPECT_EQ(paths(none), paths(state));
    // A glob that matches nothing is refused, naming it.
    const Result r = SessionRecorder::fieldsToRecord(*sim, {"Spring.*", "Sprung.*"}, none);
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("no field matches \"Sprung.*\""), std::string::npos) << r.message;
}

TEST(SessionFields, TheRootRecordsThemAndPlaybackShowsThem) {
    const fs::path dir = freshDir("root");
    auto sim = load();
    Session session;
    ASSERT_TRUE(
        Session::create(dir.string(), kScenario, std::nullopt, sim->identity(), session, kGlobs));
    SessionRecorder recorder(*sim, session, {"0", "", 0, 0, "root"}, 20 * kSecond);
    ASSERT_TRUE(recorder.start());
    std::map<Nanoseconds, double> energy;  // as readers saw it live
    const Field* live = sim->findField("Spring.Osc_Y_Energy");
    sim->addInstantObserver([&](Nanoseconds t) { energy[t] = live->elementAsDouble(0); });
    ASSERT_TRUE(sim->execute({SteeringAction::Set, "Spring.Osc_Y_Velocity", *parseLiteral("3")}));
    ASSERT_TRUE(sim->run(40 * kSecond));
    ASSERT_TRUE(recorder.finish());

    // session.txt keeps the globs; fields.txt lists what the frames hold.
    EXPECT_NE(readText(dir / "session.txt")
                  .find("\nfields Spring.Osc_Y_Energy,Ticks.Cnt_Y_Even,Chain/*.Gain_Y_Output\n"),
              std::string::npos)
        << readText(dir / "session.txt");
    Session reopened;
    ASSERT_TRUE(Session::open(dir.string(), reopened));
    EXPECT_EQ(reopened.fieldGlobs(), kGlobs);
    std::vector<std::string> recorded;
    ASSERT_TRUE(reopened.recordedFields("0", recorded));
    std::vector<const Field*> expected;
    ASSERT_TRUE(SessionRecorder::fieldsToRecord(*sim, kGlobs, expected));
    EXPECT_EQ(recorded, paths(expected));

    SessionHistory history;
    ASSERT_TRUE(history.open(reopened, "0"));
    EXPECT_EQ(history.fieldPaths(), recorded);
    const std::size_t at = offsetOf(*sim, recorded, "Spring.Osc_Y_Energy");
    for (Nanoseconds t : {0LL, 100'000'000LL, 12'300'000'000LL, 40'000'000'000LL}) {
        auto frame = history.frameAt(t);
        ASSERT_TRUE(frame) << t;
        EXPECT_EQ(doubleAt(*frame, at), energy.at(t)) << t;
    }
    EXPECT_GT(energy.at(40 * kSecond), 0.0);

    // A viewer that plays it back shows the recorded output, not its load-time value.
    auto viewer = load();
    Playback playback(*viewer, history);
    ASSERT_TRUE(playback.seek(12'300'000'000));
    EXPECT_EQ(viewer->findField("Spring.Osc_Y_Energy")->elementAsDouble(0),
              energy.at(12'300'000'000));
}

TEST(SessionFields, ABranchRecordsWhatItsParentRecords) {
    const fs::path dir = freshDir("branch");
    auto sim = load();
    Session session;
    ASSERT_TRUE(
        Session::create(dir.string(), kScenario, std::nullopt, sim->identity(), session, kGlobs));
    {
        SessionRecorder recorder(*sim, session, {"0", "", 0, 0, "root"}, 20 * kSecond);
        ASSERT_TRUE(recorder.start());
        ASSERT_TRUE(sim->run(60 * kSecond));
        ASSERT_TRUE(recorder.finish());
    }
    auto branched = load();
    ASSERT_TRUE(prepareBranch(session, *session.find("0"), 30 * kSecond, *branched));
    ASSERT_TRUE(
        branched->execute({SteeringAction::Set, "Spring.Osc_Y_Velocity", *parseLiteral("5")}));
    const SessionNode child{session.nextChildId("0"), "0", 30 * kSecond, 30 * kSecond, "kick"};
    {
        SessionRecorder recorder(*branched, session, child, 20 * kSecond);
        ASSERT_TRUE(recorder.start());
        ASSERT_TRUE(branched->run(50 * kSecond));
        ASSERT_TRUE(recorder.finish());
    }
    EXPECT_EQ(readText(dir / "nodes" / "0.1" / "fields.txt"),
              readText(dir / "nodes" / "0" / "fields.txt"));
    SessionHistory parent, kicked;
    ASSERT_TRUE(parent.open(session, "0"));
    ASSERT_TRUE(kicked.open(session, "0.1"));  // one layout along the composed history
    const std::size_t at = offsetOf(*sim, kicked.fieldPaths(), "Spring.Osc_Y_Energy");
    EXPECT_EQ(doubleAt(*kicked.frameAt(20 * kSecond), at),
              doubleAt(*parent.frameAt(20 * kSecond), at));
    EXPECT_NE(doubleAt(*kicked.frameAt(45 * kSecond), at),
              doubleAt(*parent.frameAt(45 * kSecond), at));
    EXPECT_EQ(doubleAt(*kicked.frameAt(50 * kSecond), at),
              branched->findField("Spring.Osc_Y_Energy")->elementAsDouble(0));

    // A parent whose field list is gone cannot be branched from, and nothing is left behind.
    fs::remove(dir / "nodes" / "0.1" / "fields.txt");
    auto orphan = load();
    ASSERT_TRUE(prepareBranch(session, *session.find("0"), 30 * kSecond, *orphan));
    SessionRecorder refused(*orphan, session, {"0.1.1", "0.1", 40 * kSecond, 40 * kSecond, "x"});
    EXPECT_FALSE(refused.start());
    EXPECT_FALSE(fs::exists(dir / "nodes" / "0.1.1"));
    EXPECT_EQ(session.find("0.1.1"), nullptr);
}

// A session made without globs writes session.txt as sessions always did (no "fields" line),
// records the state fields, and a session.txt from before the option opens with no globs.
TEST(SessionFields, SessionsWithoutGlobsReadAsBefore) {
    const fs::path dir = freshDir("plain");
    auto sim = load();
    Session session;
    ASSERT_TRUE(Session::create(dir.string(), kScenario, std::nullopt, sim->identity(), session));
    EXPECT_EQ(readText(dir / "session.txt").find("fields"), std::string::npos);
    {
        SessionRecorder recorder(*sim, session, {"0", "", 0, 0, "root"});
        ASSERT_TRUE(recorder.start());
        ASSERT_TRUE(sim->run(5 * kSecond));
        ASSERT_TRUE(recorder.finish());
    }
    Session reopened;
    ASSERT_TRUE(Session::open(dir.string(), reopened));
    EXPECT_TRUE(reopened.fieldGlobs().empty());
    std::vector<std::string> recorded;
    ASSERT_TRUE(reopened.recordedFields("0", recorded));
    EXPECT_EQ(recorded, paths(SessionRecorder::recordedFields(*sim)));
    SessionHistory history;
    ASSERT_TRUE(history.open(reopened, "0"));
    EXPECT_EQ(history.lastTime(), 5 * kSecond);

    // Globs that cannot be written on one line are refused before anything is made.
    const fs::path bad = freshDir("bad");
    Session refused;
    EXPECT_FALSE(Session::create(bad.string(), kScenario, std::nullopt, sim->identity(), refused,
                                 {"Spring.*,Ticks.*"}));
    EXPECT_FALSE(fs::exists(bad));
}

}  // namespace leme
