// Power-cut safety of the files the kernel replaces whole (issue 21): a snapshot, a journal
// written by --write-journal, a session's tree.txt and note.txt. A child writes new versions over
// and over and is killed at a random moment; the file must then be the previous good version or
// a new one, whole, as the project's own readers see it.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "kernel/journal.h"
#include "kernel/scenario_loader.h"
#include "kernel/session.h"
#include "kernel/snapshot_file.h"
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
using std::chrono::milliseconds;

std::vector<std::byte> bytesOf(const std::string& text) {
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    return {p, p + text.size()};
}

}  // namespace

TEST(PowerCut, SnapshotIsThePreviousOrANewOneWhole) {
    const ScratchFolder folder("snapshot");
    const std::string file = (folder / "state.snap").string();
    auto writer = loadScenarioOrNull(kBaselineScenario);
    auto checker = loadScenarioOrNull(kBaselineScenario);
    ASSERT_TRUE(writer && checker);
    // One round as the child does it, timed in a child: the kill comes at most 20 ms after the
    // child starts, or three rounds where a round takes longer (Debug with AddressSanitizer:
    // about 20 ms for a second of the baseline is not enough; under ThreadSanitizer a round
    // timed in a child, fork and copy-on-write included, is 53 ms, in the parent 28 ms, and a kill
    // before the first new snapshot is in place tests nothing).
    writer->run(writer->simulationTime() + kSecond);
    ASSERT_TRUE(storeSnapshotFile(*writer, file));
    std::chrono::microseconds round{};
    ASSERT_TRUE(timeForked(
        [&] {
            writer->run(writer->simulationTime() + kSecond);
            storeSnapshotFile(*writer, (folder / "timed.snap").string());
        },
        round));
    const std::chrono::microseconds maxDelay =
        std::max<std::chrono::microseconds>(milliseconds(20), 3 * round);
    std::string previous;
    ASSERT_TRUE(readFile(file, previous));

    KillAtRandom killer(2101);
    int replaced = 0;
    for (int kill = 0; kill < kKills; ++kill) {
        std::string error;
        ASSERT_TRUE(killer.killForked(
            maxDelay,
            [&](const std::function<void()>& ready) {
                ready();
                for (;;) {  // a second of simulation, then a snapshot, until killed
                    writer->run(writer->simulationTime() + kSecond);
                    storeSnapshotFile(*writer, file);
                }
            },
            error))
            << error;
        std::string bytes;
        ASSERT_TRUE(readFile(file, bytes)) << file << ": gone after kill " << kill;
        if (bytes == previous) continue;
        ++replaced;
        // A new version must restore, and be exactly what that state encodes to.
        const std::vector<std::byte> snapshot = bytesOf(bytes);
        const Result r = restoreSnapshot(*checker, snapshot, file);
        ASSERT_TRUE(r) << "kill " << kill << ": " << r.message;
        ASSERT_EQ(encodeSnapshot(*checker), snapshot) << "kill " << kill;
        previous = bytes;
    }
    EXPECT_GE(killer.killed(), kKills / 2) << "the writer was not killed while writing";
    EXPECT_GT(replaced, 0) << "no kill came after a new snapshot was in place";
}

TEST(PowerCut, JournalFileIsThePreviousOrANewOneWhole) {
    const ScratchFolder folder("journal");
    const std::string file = (folder / "applied.journal").string();
    // A few thousand commands, so a version is a few hundred kilobytes.
    std::string text;
    for (int i = 0; i < 4000; ++i) {
        text += formatSeconds(i * kSecond / 10) + " set Spring.Osc_P_Mass " +
                std::to_string(1 + i % 7) + "\n";
    }
    std::vector<JournalEntry> all;
    std::string error;
    ASSERT_TRUE(parseJournal(text, "generated", all, error)) << error;
    auto firstN = [&](std::size_t n) {
        return std::vector<JournalEntry>(all.begin(), all.begin() + static_cast<long>(n));
    };
    // The kill comes at most 20 ms after the child starts, or three of its longest rounds where
    // one takes longer, timed in a child as for the snapshot (the whole journal: 2.5 ms here in
    // the parent, 23 ms under ThreadSanitizer).
    std::chrono::microseconds round{};
    ASSERT_TRUE(
        timeForked([&] { writeJournalFile((folder / "timed.journal").string(), all); }, round));
    const std::chrono::microseconds maxDelay =
        std::max<std::chrono::microseconds>(milliseconds(20), 3 * round);
    ASSERT_TRUE(writeJournalFile(file, firstN(1)));

    KillAtRandom killer(2102);
    std::string previous;
    ASSERT_TRUE(readFile(file, previous));
    int replaced = 0;
    for (int kill = 0; kill < kKills; ++kill) {
        ASSERT_TRUE(killer.killForked(
            maxDelay,
            [&](const std::function<void()>& ready) {
                ready();
                for (std::size_t n = 1;; n = (n + 397) % all.size() + 1) {
                    writeJournalFile(file, firstN(n));
                }
            },
            error))
            << error;
        std::string survivor;
        ASSERT_TRUE(readFile(file, survivor)) << file << ": gone after kill " << kill;
        std::vector<JournalEntry> read;
        ASSERT_TRUE(parseJournal(survivor, file, read, error)) << "kill " << kill << ": " << error;
        ASSERT_EQ(survivor, formatJournal(firstN(read.size()))) << "kill " << kill;
        replaced += survivor != previous;
        previous = survivor;
    }
    EXPECT_GE(killer.killed(), kKills / 2);
    EXPECT_GT(replaced, 0);
}

TEST(PowerCut, SessionTreeAndNoteAreThePreviousOrANewOneWhole) {
    const ScratchFolder folder("session-index");
    const std::string dir = (folder / "session").string();
    Session session;
    ASSERT_TRUE(Session::create(dir, kTestingScenario, std::nullopt, 0x2103, session));
    // Version k of node 0 and of its note; titles and notes long enough to be cut.
    auto node = [](Nanoseconds k) {
        return SessionNode{"0", "", 0, k * kSecond,
                           "version " + std::to_string(k) + std::string(300, '.')};
    };
    auto note = [](Nanoseconds k) {
        std::string text = "note " + std::to_string(k) + "\n";
        for (int line = 0; line < 200; ++line) text += "a line of the user's note\n";
        return text;
    };
    ASSERT_TRUE(session.saveNode(node(0)));
    ASSERT_TRUE(session.setNote("0", note(0)));

    KillAtRandom killer(2103);
    Nanoseconds lastVersion = 0, lastNote = 0;
    for (int kill = 0; kill < kKills; ++kill) {
        std::string error;
        ASSERT_TRUE(killer.killForked(
            milliseconds(20),
            [&](const std::function<void()>& ready) {
                ready();
                for (Nanoseconds k = lastVersion + 1;; ++k) {
                    session.saveNode(node(k));
                    session.setNote("0", note(k));
                }
            },
            error))
            << error;
        Session opened;
        const Result r = Session::open(dir, opened);
        ASSERT_TRUE(r) << "kill " << kill << ": " << r.message;
        ASSERT_EQ(opened.nodes().size(), 1u);
        const SessionNode& n = opened.nodes()[0];
        const Nanoseconds k = n.end / kSecond;
        EXPECT_EQ(n.end, k * kSecond);
        EXPECT_EQ(n.title, node(k).title) << "kill " << kill;
        // The note is written after the tree, so it may be older, but whole.
        const std::string text = opened.note("0");
        const Nanoseconds v = text.rfind("note ", 0) == 0 ? std::atoll(text.c_str() + 5) : -1;
        EXPECT_EQ(text, note(v)) << "kill " << kill << ": note of " << text.size() << " bytes";
        EXPECT_LE(v, k);
        EXPECT_GE(v, lastNote);
        EXPECT_GE(k, lastVersion);
        lastVersion = k;
        lastNote = v;
        session = opened;  // the next writer goes on from what survived
    }
    EXPECT_GE(killer.killed(), kKills / 2);
    EXPECT_GT(lastVersion, 0);
}

}  // namespace leme::testing
