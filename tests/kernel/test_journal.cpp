#include <gtest/gtest.h>

#include <cstring>

#include "kernel/journal.h"
#include "tests/test_support.h"

namespace leme {

using testing::lit;
using testing::TwoProbes;

namespace {

// Every byte of every field's memory and of what readers see: equal means bit-identical state.
std::string stateBytes(const Simulator& sim) {
    std::string bytes;
    for (const Field* f : sim.fields()) {
        bytes.append(reinterpret_cast<const char*>(f->data()), f->byteSize());
        for (std::size_t i = 0; i < f->count(); ++i) bytes += f->elementText(i);
    }
    return bytes;
}

constexpr Nanoseconds kStep = 100'000'000;

}  // namespace

TEST(Journal, ReadsTheDocumentedFormat) {
    const std::string text =
        "# time_s  command  path                      value\n"
        "30        force    STR.STR_Y_Valid           false\n"
        "120.5     unforce  STR.STR_Y_Valid\n"
        "120.5     set      AttDet.AttDet_Y_Qinit     [0,0,0,0]\n"
        "\n"
        "121       set      Dyn.Rate   [0.1, -0.2, 3e-3]   # a comment\n"
        "122       trigger  Dyn.Recompute\n";
    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal(text, "j.txt", entries, error)) << error;
    ASSERT_EQ(entries.size(), 5u);
    EXPECT_EQ(entries[0].time, 30'000'000'000);
    EXPECT_EQ(entries[0].command.action, SteeringAction::Force);
    EXPECT_EQ(entries[0].command.target, "STR.STR_Y_Valid");
    EXPECT_EQ(entries[0].command.value.toText(), "false");
    EXPECT_EQ(entries[1].command.action, SteeringAction::Unforce);
    EXPECT_EQ(entries[2].command.value.toText(), "[0,0,0,0]");
    EXPECT_EQ(entries[3].command.value.toText(), "[0.1,-0.2,3e-3]");
    EXPECT_EQ(entries[3].line, 6);
    EXPECT_EQ(entries[4].command.action, SteeringAction::Trigger);

    // Written back and read again, nothing changes.
    std::vector<JournalEntry> again;
    ASSERT_TRUE(parseJournal(formatJournal(entries), "j2.txt", again, error)) << error;
    ASSERT_EQ(again.size(), entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
        EXPECT_EQ(formatJournalEntry(again[i]), formatJournalEntry(entries[i]));
    }
}

TEST(Journal, ErrorsNameFileLineAndColumn) {
    struct Case {
        const char* text;
        const char* expected;
    };
    const Case cases[] = {
        {"1 set A.B 1\nabc set A.B 1\n", "j:2:1: error: expected a time in seconds, got \"abc\""},
        {"  5 frob A.B 1\n", "j:1:5: error: unknown command \"frob\""},
        {"5 set\n", "j:1:6: error: missing field path"},
        {"5 set A.B [1, 2\n", "j:1:16: error: expected ',' or ']' in the list"},
        {"5 unforce A.B 3\n", "j:1:15: error: unforce takes no value"},
        {"5 set A.B 1\n4 set A.B 2\n", "j:2:1: error: time 4 is before the previous entry"},
        {"-1 set A.B 1\n", "j:1:1: error: time must not be negative"},
    };
    for (const Case& c : cases) {
        std::vector<JournalEntry> entries;
        std::string error;
        EXPECT_FALSE(parseJournal(c.text, "j", entries, error)) << c.text;
        EXPECT_EQ(error.rfind(c.expected, 0), 0u) << error;
    }
}

// Same scenario + same journal => the same bits: commands applied live between instants and the
// recorded journal replayed into a fresh simulator give identical state.
TEST(Journal, ReplayReproducesALiveSessionBitForBit) {
    TwoProbes live;
    Simulator& a = *live.sim;
    live.a->input = 1.5;
    ASSERT_TRUE(a.execute({SteeringAction::Set, "A.U_Input", lit("2.25")}));
    ASSERT_TRUE(a.run(3 * kStep));
    ASSERT_TRUE(a.execute({SteeringAction::Force, "B.U_Input", lit("-7")}));
    ASSERT_TRUE(a.run(5 * kStep + 50'000'000));  // stop between instants
    ASSERT_TRUE(a.execute({SteeringAction::Force, "A.Y_Vector[1]", lit("0.5")}));
    ASSERT_TRUE(a.execute({SteeringAction::Set, "A.U_Vector", lit("[1,2,3]")}));
    ASSERT_TRUE(a.step());
    ASSERT_TRUE(a.execute({SteeringAction::Unforce, "B.U_Input", {}}));
    ASSERT_TRUE(a.execute({SteeringAction::Trigger, "B.Step", {}}));
    ASSERT_TRUE(a.run(20 * kStep));
    ASSERT_EQ(a.journal().size(), 6u);

    // Through the text form, as a user would keep it.
    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal(formatJournal(a.journal()), "live.journal", entries, error)) << error;

    TwoProbes replay;
    Simulator& b = *replay.sim;
    replay.a->input = 1.5;
    b.scheduleJournal(entries);
    ASSERT_TRUE(b.run(20 * kStep));
    EXPECT_EQ(stateBytes(a), stateBytes(b));
    EXPECT_EQ(live.b->steps, replay.b->steps);
    EXPECT_EQ(formatJournal(a.journal()), formatJournal(b.journal()));

    // And the journal mattered: without it the state differs.
    TwoProbes plain;
    plain.a->input = 1.5;
    ASSERT_TRUE(plain.sim->run(20 * kStep));
    EXPECT_NE(stateBytes(a), stateBytes(*plain.sim));
}

// A replayed entry refused when its time comes holds the run and names the journal and the line.
TEST(Journal, AnEntryRefusedAtItsTimeNamesTheFileAndLine) {
    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal("# a journal\n0.1 set A.P_Ratio 0.5\n0.3 set A.P_Ratio nonsense\n",
                             "steps.journal", entries, error))
        << error;
    TwoProbes replay;
    replay.sim->scheduleJournal(entries, "steps.journal");
    const Result r = replay.sim->run(5 * kStep);
    ASSERT_FALSE(r);
    EXPECT_NE(r.message.find("steps.journal:3: "), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("A.P_Ratio"), std::string::npos) << r.message;
    EXPECT_EQ(replay.sim->simulationTime(), 2 * kStep);  // held before the 0.3 s instant ran
}

// Who sent a command (a remote client) is a trailing "# by ORIGIN" comment: written by
// formatJournalEntry, read back by parseJournal, and nothing else on the line changes, so a
// journal without it reads as before and an ordinary comment names nobody.
TEST(Journal, TheSenderIsATrailingCommentThatReadsBack) {
    JournalEntry entry;
    entry.time = 2'500'000'000;
    entry.command.action = SteeringAction::Force;
    entry.command.target = "STR.STR_Y_Valid";
    entry.command.value = lit("false");
    const std::string plain = formatJournalEntry(entry);
    entry.command.origin = "remote:alice";
    const std::string signed_ = formatJournalEntry(entry);
    EXPECT_EQ(signed_, plain + "  # by remote:alice");

    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal(signed_ + "\n3 unforce STR.STR_Y_Valid  # back at 3 s\n", "r.journal",
                             entries, error))
        << error;
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].command.origin, "remote:alice");
    EXPECT_EQ(entries[0].command.target, "STR.STR_Y_Valid");
    EXPECT_EQ(entries[0].command.value.toText(), "false");
    EXPECT_EQ(entries[1].command.origin, "");
    EXPECT_EQ(formatJournal(entries),
              "# time_s  command  path                              value\n" + signed_ + "\n" +
                  formatJournalEntry(entries[1]) + "\n");
}

}  // namespace leme
