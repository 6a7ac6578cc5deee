// Power-cut safety of a session being recorded (issue 21): frames.bin and journal.txt are
// appended, keyframes and tree.txt replaced whole. A recording killed at a random moment must
// open, and what it holds must be the start of the same recording made without a kill, bit for
// bit: every complete chunk of frames, every complete journal line, every keyframe.

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <limits>
#include <map>
#include <random>

#include "kernel/frame_file.h"
#include "kernel/scenario_loader.h"
#include "kernel/session.h"
#include "kernel/session_history.h"
#include "kernel/session_recorder.h"
#include "tests/reliability/kill_at_random.h"
#include "tests/reliability/power_cut_support.h"
#include "tests/test_support.h"

namespace leme::testing {

namespace {

namespace fs = std::filesystem;

std::unique_ptr<Simulator> loadScenarioOrNull(const std::string& scenario) {
    LoadedScenario loaded = loadScenario(scenario, allModels());
    return loaded.errors.empty() ? std::move(loaded.simulator) : nullptr;
}

constexpr Nanoseconds kUntil = 200 * kSecond;  // 20 chunks of frames, 100 keyframes

// A steering command every 0.5 s, so the journal grows all along.
std::vector<JournalEntry> steering() {
    std::string text;
    for (Nanoseconds t = kSecond; t < kUntil; t += kSecond / 2) {
        text += formatSeconds(t) + " set Sensor.Gain_P_Bias " + std::to_string(t % 7) + "\n";
    }
    std::vector<JournalEntry> entries;
    std::string error;
    parseJournal(text, "steering", entries, error);
    return entries;
}

// Node 0 of the session in `dir` (made before), recorded with a keyframe every 2 s. `runTime`:
// how long the run took, without the syncs of start and finish (a busy disk stalls those).
bool record(const std::string& dir, const std::function<void()>& ready,
            std::chrono::microseconds* runTime = nullptr) {
    auto sim = loadScenarioOrNull(kTestingScenario);
    Session session;
    if (!sim || !Session::open(dir, session)) return false;
    sim->scheduleJournal(steering(), "power-cut steering");
    ready();
    SessionRecorder recorder(*sim, session, {"0", "", 0, 0, "recorded"}, 2 * kSecond);
    if (!recorder.start()) return false;
    const auto start = std::chrono::steady_clock::now();
    if (!sim->run(kUntil)) return false;
    if (runTime) {
        *runTime = std::chrono::duration_cast<std::chrono::microseconds>(
            std::chrono::steady_clock::now() - start);
    }
    return recorder.finish().ok;
}

std::string makeSession(const fs::path& dir) {
    Session session;
    Session::create(dir.string(), kTestingScenario, std::nullopt, 0x2104, session);
    return dir.string();
}

// What a recording holds, read back the way Leme reads it.
struct Recorded {
    std::vector<std::string> frames;  // every frame of every complete chunk
    std::uint64_t tornBytes = 0;      // the torn chunk at the end, skipped
    std::vector<std::string> journal;
    bool tornJournal = false;                      // a last line without its newline
    std::map<std::string, std::string> keyframes;  // file name -> bytes
    std::vector<std::string> fields;
    std::uint64_t historyFrames = 0;  // what playback and export see (up to the node's end)
};

std::string readRecorded(const std::string& dir, Recorded& out) {
    Session session;
    if (Result r = Session::open(dir, session); !r) return r.message;
    if (!session.find("0")) return "";  // killed before the node was listed: nothing to read
    if (Result r = session.recordedFields("0", out.fields); !r) return r.message;
    const fs::path node = session.nodeDirectory("0");
    FrameReader frames;
    if (Result r = frames.open((node / "frames.bin").string()); !r) return r.message;
    frames.forEach(std::numeric_limits<Nanoseconds>::min(), std::numeric_limits<Nanoseconds>::max(),
                   [&](const std::byte* frame) {
                       out.frames.emplace_back(reinterpret_cast<const char*>(frame),
                                               frames.frameSize());
                   });
    out.tornBytes = frames.droppedBytes();
    SessionHistory history;
    if (Result r = history.open(session, "0"); !r) return r.message;
    history.forEach([&](const std::byte*) { ++out.historyFrames; });

    std::vector<JournalEntry> journal;
    if (Result r = session.composedJournal("0", std::numeric_limits<Nanoseconds>::max(), journal);
        !r) {
        return r.message;
    }
    for (const JournalEntry& e : journal) out.journal.push_back(formatJournalEntry(e));
    std::string text;
    readFile((node / "journal.txt").string(), text);
    out.tornJournal = !text.empty() && text.back() != '\n';

    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(node / "keyframes", ec)) {
        if (entry.path().extension() != ".snap") continue;  // a .tmp a kill left is not one
        readFile(entry.path().string(), out.keyframes[entry.path().filename().string()]);
    }
    return "";
}

template <typename T>
bool isPrefix(const std::vector<T>& part, const std::vector<T>& whole) {
    return part.size() <= whole.size() && std::equal(part.begin(), part.end(), whole.begin());
}

}  // namespace

TEST(PowerCut, KilledSessionHoldsTheStartOfTheRecordingBitForBit) {
    const ScratchFolder root("session-recording");
    const std::string whole = makeSession(root / "whole");
    std::chrono::microseconds runTime;
    ASSERT_TRUE(record(
        whole, [] {}, &runTime));
    Recorded reference;
    ASSERT_EQ(readRecorded(whole, reference), "");
    ASSERT_FALSE(reference.frames.empty());
    ASSERT_FALSE(reference.journal.empty());

    KillAtRandom killer(2104);
    int tornChunks = 0, tornJournals = 0, withFrames = 0;
    for (int kill = 0; kill < kKills; ++kill) {
        const std::string dir = makeSession(root / std::to_string(kill));
        std::string error;
        ASSERT_TRUE(killer.killForked(
            runTime * 3 / 4,  // so that nearly every kill lands in the run
            [&](const std::function<void()>& ready) { record(dir, ready); }, error))
            << error;
        Recorded got;
        ASSERT_EQ(readRecorded(dir, got), "") << "kill " << kill;
        EXPECT_TRUE(isPrefix(got.frames, reference.frames))
            << "kill " << kill << ": " << got.frames.size() << " frames not those recorded";
        EXPECT_LE(got.historyFrames, got.frames.size());
        EXPECT_TRUE(isPrefix(got.journal, reference.journal))
            << "kill " << kill << ": " << got.journal.size() << " journal entries";
        if (!got.fields.empty()) {
            EXPECT_EQ(got.fields, reference.fields);
        }
        for (const auto& [name, bytes] : got.keyframes) {
            EXPECT_EQ(bytes, reference.keyframes[name]) << "kill " << kill << ": keyframe " << name;
        }
        tornChunks += got.tornBytes > 0;
        tornJournals += got.tornJournal;
        withFrames += !got.frames.empty();
    }
    std::cout << "session recording: " << killer.killed() << " kills (" << withFrames
              << " with frames), " << tornChunks << " torn last chunks, " << tornJournals
              << " torn last journal lines; whole run " << reference.frames.size() << " frames\n";
    EXPECT_GE(killer.killed(), kKills / 2);
    EXPECT_GT(withFrames, 0);
}

// A kill lands inside an append only now and then; cutting the appended files of a whole
// recording at random bytes puts it in the middle of a record every time.
TEST(PowerCut, SessionCutAtAnyByteOpensWithTheRecordsBeforeTheCut) {
    const ScratchFolder root("session-cut");
    const std::string whole = makeSession(root / "whole");
    ASSERT_TRUE(record(whole, [] {}));
    Recorded reference;
    ASSERT_EQ(readRecorded(whole, reference), "");
    const fs::path copy = root / "cut";
    fs::copy(whole, copy, fs::copy_options::recursive);
    std::mt19937 random(2110);
    for (const char* name : {"journal.txt", "frames.bin"}) {
        const fs::path original = fs::path(whole) / "nodes" / "0" / name;
        const fs::path file = copy / "nodes" / "0" / name;
        std::uniform_int_distribution<std::uintmax_t> at(0, fs::file_size(original));
        for (int cut = 0; cut < kKills; ++cut) {
            fs::copy_file(original, file, fs::copy_options::overwrite_existing);
            const std::uintmax_t size = at(random);
            fs::resize_file(file, size);
            Recorded got;
            ASSERT_EQ(readRecorded(copy.string(), got), "") << name << " cut at " << size;
            EXPECT_TRUE(isPrefix(got.frames, reference.frames)) << name << " cut at " << size;
            EXPECT_TRUE(isPrefix(got.journal, reference.journal)) << name << " cut at " << size;
        }
        fs::copy_file(original, file, fs::copy_options::overwrite_existing);
    }
}

}  // namespace leme::testing
