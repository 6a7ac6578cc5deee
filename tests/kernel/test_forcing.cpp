// The forcing rules of thesis Fig 5.9 (section 5.3): a forced output propagates its forced value
// downstream while the provider keeps computing its actual value; a forced input ignores its link
// and keeps the forced value. Arrays are forced per element.

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace leme {

using testing::lit;
using testing::TwoProbes;

namespace {
constexpr Nanoseconds kStep = 100'000'000;
}

TEST(Forcing, ForcedOutputPropagatesItsForcedValue) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    t.a->input = 5.0;
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "A.Y_Output", lit("7")}));
    ASSERT_TRUE(sim.run(kStep));  // instants 0 and 0.1
    EXPECT_EQ(t.a->output, 5.0);  // the provider still computes its actual value
    EXPECT_EQ(sim.findField("A.Y_Output")->valueText(), "7");  // readers see the forced value
    EXPECT_EQ(t.b->seenInput, 7.0);  // and so does the consumer through the link
}

TEST(Forcing, ForcedInputIgnoresItsLink) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    t.a->input = 5.0;
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "B.U_Input", lit("3")}));
    ASSERT_TRUE(sim.run(kStep));
    EXPECT_EQ(t.a->output, 5.0);
    EXPECT_EQ(t.b->seenInput, 3.0);
    // Unforced, the link flows again at the next instant.
    ASSERT_TRUE(sim.execute({SteeringAction::Unforce, "B.U_Input", {}}));
    ASSERT_TRUE(sim.run(2 * kStep));
    EXPECT_EQ(t.b->seenInput, 5.0);
}

// A forced input or parameter is pinned even against the owner writing its own variable.
TEST(Forcing, ForcedInputIsReappliedBeforeEachEntryPoint) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "A.U_Input", lit("2")}));
    EXPECT_EQ(t.a->input, 2.0);  // written through at once
    t.a->input = 100.0;          // the model (or anything) moves it
    ASSERT_TRUE(sim.run(0));
    EXPECT_EQ(t.a->seenInput, 2.0);
}

TEST(Forcing, ArraysAreForcedPerElement) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    t.a->vectorIn = {1, 2, 3};
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "B.U_Vector[1]", lit("9")}));
    ASSERT_TRUE(sim.run(kStep));
    EXPECT_EQ(t.b->vectorOut, Eigen::Vector3d(1, 9, 3));
    // Forcing one element of an output: downstream sees it on that element only.
    ASSERT_TRUE(sim.execute({SteeringAction::Unforce, "B.U_Vector", {}}));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "A.Y_Vector[2]", lit("-4")}));
    ASSERT_TRUE(sim.run(3 * kStep));
    EXPECT_EQ(t.a->vectorOut, Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(t.b->vectorOut, Eigen::Vector3d(1, 2, -4));
    EXPECT_TRUE(sim.findField("A.Y_Vector")->isForced(2));
    EXPECT_FALSE(sim.findField("A.Y_Vector")->isForced(0));
}

TEST(Forcing, SetOnAForcedFieldIsRefused) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "A.P_Ratio", lit("0.75")}));
    Result r = sim.execute({SteeringAction::Set, "A.P_Ratio", lit("0.1")});
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("is forced"), std::string::npos);
    EXPECT_EQ(t.a->ratio, 0.75);
    // A forced value is range-checked like a set.
    EXPECT_FALSE(sim.execute({SteeringAction::Force, "A.P_Ratio", lit("3")}));
    EXPECT_EQ(t.a->ratio, 0.75);
}

TEST(Links, RefuseMismatchedAndDoubleLinks) {
    Simulator sim;
    sim.addModel(std::make_unique<testing::Probe>("A"));
    sim.addModel(std::make_unique<testing::Probe>("B"));
    sim.configure();
    Result r = sim.addLink("A.Y_Output", "B.U_Vector");
    EXPECT_FALSE(r);
    EXPECT_EQ(r.message, "cannot link A.Y_Output (double) to B.U_Vector (vector3)");
    EXPECT_FALSE(sim.addLink("A.U_Input", "B.U_Input"));   // from an input
    EXPECT_FALSE(sim.addLink("A.Y_Output", "B.P_Ratio"));  // into a parameter
    ASSERT_TRUE(sim.addLink("A.Y_Output", "B.U_Input"));
    r = sim.addLink("B.Y_Output", "B.U_Input");
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("already linked from A.Y_Output"), std::string::npos);
    ASSERT_TRUE(sim.removeLinkTo("B.U_Input"));
    EXPECT_TRUE(sim.addLink("B.Y_Output", "B.U_Input"));
}

}  // namespace leme

namespace leme {

// Force then unforce leaves no trace on an input or parameter: the value before comes back.
TEST(Forcing, UnforceGivesBackThePreviousValue) {
    testing::TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "A.P_Table", testing::lit("[0.1,0.2,0.3,0.4]")}));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "A.P_Table[2]", testing::lit("-1")}));
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "A.P_Table[2]", testing::lit("1")}));
    EXPECT_EQ(t.a->table[2], 1.0);
    ASSERT_TRUE(sim.execute({SteeringAction::Unforce, "A.P_Table", {}}));
    EXPECT_EQ(sim.findField("A.P_Table")->valueText(), "[0.1,0.2,0.3,0.4]");
}

}  // namespace leme
