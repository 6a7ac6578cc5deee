// Live topology and scheduling as steering commands (issue 13; thesis Table 5.1
// "Topology/communication" and "Resource allocation", scenario 6.12): link, unlink and
// reschedule are journaled, refused with a reason, kept in snapshots and replayed exactly; and
// everything posted to the simulator is applied in the order it was posted.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "kernel/journal.h"
#include "tests/test_support.h"

namespace leme {
namespace {

using testing::lit;
using testing::TwoProbes;

SteeringCommand linkCommand(const std::string& from, const std::string& to) {
    SteeringCommand c{SteeringAction::Link, to, {}};
    c.source = from;
    return c;
}

SteeringCommand rescheduleCommand(const std::string& task, double period, double offset = 0) {
    SteeringCommand c{SteeringAction::Reschedule, task, {}};
    c.period = secondsToNanoseconds(period);
    c.offset = secondsToNanoseconds(offset);
    return c;
}

TEST(LiveTopology, JournalReadsAndWritesTheNewCommands) {
    const std::string text =
        "0.5  link        A.Y_Output -> B.U_Input\n"
        "1    unlink      B.U_Input\n"
        "2    link        A.P_Table[1] -> B.U_Input\n"
        "3    reschedule  Main 0.5 0.2\n";
    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal(text, "j", entries, error)) << error;
    ASSERT_EQ(entries.size(), 4u);
    EXPECT_EQ(entries[0].command.action, SteeringAction::Link);
    EXPECT_EQ(entries[0].command.source, "A.Y_Output");
    EXPECT_EQ(entries[0].command.target, "B.U_Input");
    EXPECT_EQ(entries[1].command.action, SteeringAction::Unlink);
    EXPECT_EQ(entries[2].command.source, "A.P_Table[1]");
    EXPECT_EQ(entries[3].command.period, 500'000'000);
    EXPECT_EQ(entries[3].command.offset, 200'000'000);
    // What formatJournal writes reads back to the same commands.
    std::vector<JournalEntry> again;
    ASSERT_TRUE(parseJournal(formatJournal(entries), "j", again, error)) << error;
    ASSERT_EQ(again.size(), 4u);
    for (std::size_t i = 0; i < again.size(); ++i) {
        EXPECT_EQ(formatJournalEntry(again[i]), formatJournalEntry(entries[i]));
    }
    EXPECT_FALSE(parseJournal("1 link A.Y_Output B.U_Input\n", "j", again, error));
    EXPECT_NE(error.find("j:1:"), std::string::npos) << error;
    EXPECT_FALSE(parseJournal("1 reschedule Main -1\n", "j", again, error));
    EXPECT_NE(error.find("period"), std::string::npos) << error;
}

// A word as wide as its column keeps a space after it: every line written reads back.
TEST(LiveTopology, WideWordsInAJournalLineStillReadBack) {
    JournalEntry entry;
    entry.time = 12345'678901'000;  // 12345.678901 s: ten characters or more
    entry.command =
        SteeringCommand{SteeringAction::Link, "Bb.Some_Long_Input_Field_Name_Here[2]", {}};
    entry.command.source = "Aa.Some_Long_Output_Field_Name_Here[1]";
    std::vector<JournalEntry> back;
    std::string error;
    ASSERT_TRUE(parseJournal(formatJournalEntry(entry) + "\n", "j", back, error)) << error;
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].time, entry.time);
    EXPECT_EQ(back[0].command.source, entry.command.source);
    EXPECT_EQ(back[0].command.target, entry.command.target);
    // A period of zero is refused, however the command was made.
    TwoProbes p;
    SteeringCommand zero{SteeringAction::Reschedule, "Main", {}};
    EXPECT_FALSE(p.sim->execute(zero));
}

TEST(LiveTopology, LinkAndUnlinkWhileRunningAreRefusedWithTheReason) {
    TwoProbes p;
    Simulator& sim = *p.sim;
    // An input takes one link.
    Result r = sim.execute(linkCommand("B.Y_Output", "B.U_Input"));
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("already linked from A.Y_Output"), std::string::npos) << r.message;
    // Type and size must fit; a scalar takes one element of the same kind.
    r = sim.execute(linkCommand("A.Y_Vector", "B.U_Input"));
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("vector3"), std::string::npos) << r.message;
    EXPECT_FALSE(sim.execute(linkCommand("A.Y_Output", "B.P_Ratio")));  // into a parameter
    EXPECT_FALSE(sim.execute(linkCommand("A.Nothing", "B.U_Input")));
    EXPECT_FALSE(sim.execute({SteeringAction::Unlink, "B.P_Ratio", {}}));  // not linked
    EXPECT_TRUE(sim.journal().empty());  // refused commands are not journaled

    // Rewire B.U_Input to one element of A's vector while running.
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "A.U_Vector", lit("[1,2,3]")}));
    ASSERT_TRUE(sim.run(secondsToNanoseconds(0.3)));
    EXPECT_EQ(p.b->input, p.a->output);
    ASSERT_TRUE(sim.execute({SteeringAction::Unlink, "B.U_Input", {}}));
    ASSERT_TRUE(sim.execute(linkCommand("A.Y_Vector[2]", "B.U_Input")));
    ASSERT_TRUE(sim.run(secondsToNanoseconds(0.5)));
    EXPECT_EQ(p.b->input, 3.0);
    ASSERT_EQ(sim.journal().size(), 3u);
    EXPECT_EQ(sim.journal()[2].command.source, "A.Y_Vector[2]");
    // The scenario's identity is what it loaded with: a snapshot taken now restores into a
    // fresh load of the same scenario.
    TwoProbes fresh;
    EXPECT_EQ(sim.identity(), fresh.sim->identity());
}

TEST(LiveTopology, SnapshotsCarryTheLinksAndReplayIsExact) {
    TwoProbes live;
    ASSERT_TRUE(live.sim->execute({SteeringAction::Set, "A.U_Vector", lit("[4,5,6]")}));
    ASSERT_TRUE(live.sim->run(secondsToNanoseconds(0.2)));
    ASSERT_TRUE(live.sim->execute({SteeringAction::Unlink, "B.U_Input", {}}));
    ASSERT_TRUE(live.sim->execute(linkCommand("A.Y_Vector[0]", "B.U_Input")));
    StateWriter snapshot;
    live.sim->storeState(snapshot);
    ASSERT_TRUE(live.sim->run(secondsToNanoseconds(1.0)));

    // Restored into a fresh load, the rewired input follows A.Y_Vector[0].
    TwoProbes restored;
    ASSERT_TRUE(restored.sim->restoreState(snapshot.bytes().data(), snapshot.bytes().size()));
    ASSERT_EQ(restored.sim->links().size(), 2u);
    ASSERT_TRUE(restored.sim->execute({SteeringAction::Set, "A.U_Vector", lit("[7,8,9]")}));
    ASSERT_TRUE(restored.sim->run(secondsToNanoseconds(0.5)));
    EXPECT_EQ(restored.b->input, 7.0);

    // The live journal replayed on a fresh load gives the same bytes.
    TwoProbes replay;
    replay.sim->scheduleJournal(live.sim->journal());
    ASSERT_TRUE(replay.sim->run(secondsToNanoseconds(1.0)));
    EXPECT_EQ(replay.b->input, live.b->input);
    EXPECT_EQ(replay.b->input, 4.0);
}

TEST(LiveTopology, RescheduleMovesATaskToTheGridOfItsNewPeriod) {
    TwoProbes p;
    Simulator& sim = *p.sim;
    ASSERT_TRUE(sim.run(secondsToNanoseconds(1.0)));  // 11 steps: 0, 0.1 ... 1.0
    ASSERT_EQ(p.a->steps, 11);
    // Applied after the instant at 1.0: the next grid point of 0.25 s at or after 1.1 is 1.25.
    ASSERT_TRUE(sim.execute(rescheduleCommand("Main", 0.25)));
    EXPECT_EQ(sim.scheduler().nextTime(), secondsToNanoseconds(1.25));
    ASSERT_TRUE(sim.run(secondsToNanoseconds(2.0)));
    EXPECT_EQ(p.a->steps, 11 + 4);  // 1.25, 1.5, 1.75, 2.0
    // With an offset, the grid is offset + k * period.
    ASSERT_TRUE(sim.execute(rescheduleCommand("Main", 1.0, 0.3)));
    EXPECT_EQ(sim.scheduler().nextTime(), secondsToNanoseconds(2.3));
    ASSERT_EQ(sim.journal().size(), 2u);
    EXPECT_EQ(sim.journal()[0].time, secondsToNanoseconds(1.1));
    EXPECT_EQ(formatJournalEntry(sim.journal()[1]),
              "2.25      reschedule Main" + std::string(30, ' ') + "1 0.3");

    Result r = sim.execute(rescheduleCommand("Nothing", 1.0));
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("unknown task Nothing"), std::string::npos);
    // Replayed on a fresh load, the schedule moves at the same instants.
    TwoProbes replay;
    replay.sim->scheduleJournal(sim.journal());
    ASSERT_TRUE(replay.sim->run(secondsToNanoseconds(5.0)));
    ASSERT_TRUE(sim.run(secondsToNanoseconds(5.0)));
    EXPECT_EQ(replay.a->steps, p.a->steps);
    EXPECT_EQ(p.a->steps, 15 + 3);  // 2.3, 3.3, 4.3
}

TEST(CommandQueue, EverythingPostedIsAppliedInTheOrderPosted) {
    TwoProbes p;
    Simulator& sim = *p.sim;
    // A task adds an adapter, then a command uses it: before one queue, steering jumped ahead of
    // tasks and this command met no adapter.
    auto added = sim.post([](Simulator& s) {
        return s.addAdapter({.name = "Ratio", .target = "A.P_Ratio", .scale = 0.5});
    });
    auto sent = sim.post(SteeringCommand{SteeringAction::Set, "@Ratio", lit("0.8")});
    std::vector<double> seen;
    auto read = sim.post([&](Simulator&) {
        seen.push_back(p.a->ratio);
        return Result::success();
    });
    auto setAgain = sim.post(SteeringCommand{SteeringAction::Set, "A.P_Ratio", lit("0.1")});
    auto readAgain = sim.post([&](Simulator&) {
        seen.push_back(p.a->ratio);
        return Result::success();
    });
    ASSERT_TRUE(sim.run(secondsToNanoseconds(0)));
    EXPECT_TRUE(added.get());
    EXPECT_TRUE(sent.get()) << "the adapter posted before the command must exist";
    EXPECT_TRUE(read.get());
    EXPECT_TRUE(setAgain.get());
    EXPECT_TRUE(readAgain.get());
    EXPECT_EQ(seen, (std::vector<double>{0.4, 0.1}));
}

TEST(AdapterStages, SeededNoiseIsReproducibleAndHasItsMeanAndDeviation) {
    AdapterSpec spec;
    std::size_t bad = 0;
    std::string error;
    ASSERT_TRUE(parseAdapterSpec({"Noisy", "->", "A.U_Input", "noise", "0.5", "0.2", "seed", "7"},
                                 spec, bad, error))
        << error;
    EXPECT_EQ(spec.toText(), "Noisy -> A.U_Input noise 0.5 0.2 seed 7");
    SteeringAdapter a(spec);
    SteeringAdapter b(spec);
    const int n = 4000;
    double sum = 0;
    double sumSquares = 0;
    for (int i = 0; i < n; ++i) {
        const auto ta = a.transfer(lit("1"));
        const auto tb = b.transfer(lit("1"));
        ASSERT_EQ(ta.value.toText(), tb.value.toText());  // same seed, same draws
        a.commit(ta.value);
        b.commit(tb.value);
        const double x = std::stod(ta.value.items[0]) - 1.0;
        sum += x;
        sumSquares += x * x;
    }
    const double mean = sum / n;
    const double stddev = std::sqrt(sumSquares / n - mean * mean);
    // Sampling error of the mean is 0.2 / sqrt(4000) = 0.0032; of the deviation about 0.0022.
    EXPECT_NEAR(mean, 0.5, 4 * 0.0032);
    EXPECT_NEAR(stddev, 0.2, 4 * 0.0023);
    // A different seed gives different draws.
    ASSERT_TRUE(parseAdapterSpec({"Noisy", "->", "A.U_Input", "noise", "0.5", "0.2", "seed", "8"},
                                 spec, bad, error));
    SteeringAdapter c(spec);
    const SteeringAdapter firstOfSeven(a.spec());
    EXPECT_NE(c.transfer(lit("1")).value.toText(), firstOfSeven.transfer(lit("1")).value.toText());
}

TEST(AdapterStages, AzimuthElevationBecomesAUnitVectorAndIsJournaledAsIt) {
    TwoProbes p;
    Simulator& sim = *p.sim;
    // Thesis 6.5: the Sun at azimuth 70 deg, elevation -2 deg, given in degrees through the scale.
    ASSERT_TRUE(sim.addAdapter({.name = "SunAzEl",
                                .target = "A.U_Vector",
                                .scale = 0.017453292519943295,
                                .azimuthElevation = true}));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "@SunAzEl", lit("[70,-2]")}));
    const double az = 70 * 0.017453292519943295;
    const double el = -2 * 0.017453292519943295;
    EXPECT_DOUBLE_EQ(p.a->vectorIn.x(), std::cos(el) * std::cos(az));
    EXPECT_DOUBLE_EQ(p.a->vectorIn.y(), std::cos(el) * std::sin(az));
    EXPECT_DOUBLE_EQ(p.a->vectorIn.z(), std::sin(el));
    EXPECT_NEAR(p.a->vectorIn.norm(), 1.0, 1e-15);
    ASSERT_EQ(sim.journal().size(), 1u);
    EXPECT_EQ(sim.journal()[0].command.target, "A.U_Vector");  // the final value, on the field
    EXPECT_EQ(sim.journal()[0].command.value.items.size(), 3u);
    // Anything but two numbers is refused.
    EXPECT_FALSE(sim.execute({SteeringAction::Force, "@SunAzEl", lit("[1,2,3]")}));
}

TEST(AdapterStages, AClampIsReportedInTheAnswer) {
    TwoProbes p;
    ASSERT_TRUE(p.sim->addAdapter({.name = "R", .target = "A.P_Ratio", .max = 0.9}));
    const Result r = p.sim->execute({SteeringAction::Set, "@R", lit("3")});
    ASSERT_TRUE(r);
    EXPECT_NE(r.message.find("clamped 3 -> 0.9"), std::string::npos) << r.message;
    EXPECT_EQ(p.a->ratio, 0.9);
}

}  // namespace
}  // namespace leme
