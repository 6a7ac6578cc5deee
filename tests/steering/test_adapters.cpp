// Steering adapters (thesis 5.3, Fig 5.7): transfer function, clamp, rules, trigger, journal.

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace leme {

using testing::lit;
using testing::TwoProbes;

namespace {
AdapterSpec spec(const std::string& text) {
    std::vector<std::string> words;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find(' ', start), text.size());
        words.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    AdapterSpec s;
    std::size_t bad = 0;
    std::string error;
    EXPECT_TRUE(parseAdapterSpec(words, s, bad, error)) << error;
    return s;
}
}  // namespace

TEST(Adapters, ScaleBiasAndClampThenJournalTheFinalValue) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    // A widget in kilometres steering a field in metres, bounded.
    ASSERT_TRUE(sim.addAdapter(spec("Km -> A.U_Input scale 1000 bias 6378137 min 6.5e6 max 8e6")));
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "@Km", lit("700")}));
    EXPECT_EQ(t.a->input, 7078137.0);  // 700 km above the equatorial radius
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "@Km", lit("5000")}));
    EXPECT_EQ(t.a->input, 8e6);  // clamped
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "@Km", lit("-1000")}));
    EXPECT_EQ(t.a->input, 6.5e6);
    ASSERT_EQ(sim.journal().size(), 3u);
    EXPECT_EQ(sim.journal()[0].command.target, "A.U_Input");  // the field, not the adapter
    EXPECT_EQ(sim.journal()[1].command.value.toText(), "8000000");
    EXPECT_EQ(sim.journal()[2].command.action, SteeringAction::Force);
}

TEST(Adapters, VectorsElementwiseAndOneElement) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.addAdapter(spec("Dir -> A.U_Vector scale 2 max 5")));
    ASSERT_TRUE(sim.addAdapter(spec("Z -> A.U_Vector[2] bias 1")));
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "@Dir", lit("[1,2,3]")}));
    EXPECT_EQ(t.a->vectorIn, Eigen::Vector3d(2, 4, 5));
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "@Z", lit("-1")}));
    EXPECT_EQ(t.a->vectorIn, Eigen::Vector3d(2, 4, 0));
}

TEST(Adapters, ThresholdHoldsBackSmallChanges) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.addAdapter(spec("Coarse -> A.P_Ratio threshold 0.1")));
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "@Coarse", lit("0.5")}));
    Result small = sim.execute({SteeringAction::Set, "@Coarse", lit("0.55")});
    EXPECT_TRUE(small);  // not an error, but not applied
    EXPECT_NE(small.message.find("below the threshold"), std::string::npos);
    EXPECT_EQ(t.a->ratio, 0.5);
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "@Coarse", lit("0.65")}));
    EXPECT_EQ(t.a->ratio, 0.65);
    EXPECT_EQ(sim.journal().size(), 2u);
}

TEST(Adapters, InhibitedRefusesAndChangesNothing) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.addAdapter(spec("Locked -> A.P_Ratio inhibited")));
    Result r = sim.execute({SteeringAction::Set, "@Locked", lit("0.9")});
    EXPECT_FALSE(r);
    EXPECT_EQ(r.message, "adapter @Locked is inhibited");
    EXPECT_EQ(t.a->ratio, 0.5);
    sim.findAdapter("Locked")->setInhibited(false);
    EXPECT_TRUE(sim.execute({SteeringAction::Set, "@Locked", lit("0.9")}));
}

TEST(Adapters, TriggerRunsTheEntryPointAfterEachPassAndIsJournaled) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.addAdapter(spec("Kick -> B.U_Input trigger B.Step")));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "@Kick", lit("4")}));
    EXPECT_EQ(t.b->steps, 1);
    EXPECT_EQ(t.b->seenInput, 4.0);  // the entry point saw the new value at once
    ASSERT_EQ(sim.journal().size(), 2u);
    EXPECT_EQ(formatJournalEntry(sim.journal()[1]), "0         trigger  B.Step");
}

TEST(Adapters, RefusalsNameTheProblem) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    EXPECT_FALSE(sim.addAdapter(spec("X -> A.Nope")));
    EXPECT_FALSE(sim.addAdapter(spec("X -> A.P_Ratio trigger A.Nope")));
    EXPECT_FALSE(sim.addAdapter(spec("X -> A.P_Ratio[1]")));
    ASSERT_TRUE(sim.addAdapter(spec("X -> A.P_Ratio max 2")));
    EXPECT_FALSE(sim.addAdapter(spec("X -> A.P_Small")));  // duplicate name
    // The field's own range still applies after the adapter.
    Result r = sim.execute({SteeringAction::Set, "@X", lit("1.5")});
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("A.P_Ratio: 1.5 is outside the range [0, 1]"), std::string::npos);
    EXPECT_FALSE(sim.execute({SteeringAction::Set, "@Nobody", lit("1")}));
    std::vector<std::string> words = {"X", "->", "A.P_Ratio", "gain", "2"};
    AdapterSpec s;
    std::size_t bad = 0;
    std::string error;
    EXPECT_FALSE(parseAdapterSpec(words, s, bad, error));
    EXPECT_EQ(bad, 3u);
}

}  // namespace leme
