#include <gtest/gtest.h>

#include "kernel/simulator.h"
#include "tests/test_support.h"

namespace leme {

using testing::lit;
using testing::TwoProbes;

TEST(Field, SetsEveryType) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    EXPECT_TRUE(sim.findField("A.P_Flag")->set(lit("true")));
    EXPECT_TRUE(t.a->flag);
    EXPECT_TRUE(sim.findField("A.P_Small")->set(lit("-5")));
    EXPECT_EQ(t.a->small, -5);
    // int64 keeps every digit (a double would round this).
    EXPECT_TRUE(sim.findField("A.P_Big")->set(lit("9007199254740993")));
    EXPECT_EQ(t.a->big, 9007199254740993LL);
    EXPECT_TRUE(sim.findField("A.U_Vector")->set(lit("[1, 2.5, -3]")));
    EXPECT_EQ(t.a->vectorIn, Eigen::Vector3d(1, 2.5, -3));
    EXPECT_TRUE(sim.findField("A.Y_Quaternion")->set(lit("[0,0,0.6,0.8]")));
    EXPECT_DOUBLE_EQ(t.a->quaternion.z(), 0.6);
    EXPECT_DOUBLE_EQ(t.a->quaternion.w(), 0.8);
    EXPECT_TRUE(sim.findField("A.P_Table")->set(lit("[0.5]"), std::nullopt).ok == false);
    EXPECT_TRUE(sim.findField("A.P_Table")->set(lit("-1"), 3));
    EXPECT_EQ(t.a->table[3], -1.0);
    EXPECT_TRUE(sim.findField("A.P_Mode")->set(lit("Auto")));
    EXPECT_EQ(t.a->mode, 2);
    EXPECT_TRUE(sim.findField("A.P_Mode")->set(lit("1")));
    EXPECT_EQ(t.a->mode, 1);
    EXPECT_EQ(sim.findField("A.U_Vector")->valueText(), "[1,2.5,-3]");
}

// Each refusal names the field and the rule, and leaves the value as it was.
TEST(Field, RefusesBadValuesAndChangesNothing) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    struct Case {
        const char* path;
        const char* value;
        std::optional<std::size_t> element;
        const char* expected;
    };
    const Case cases[] = {
        {"A.P_Flag", "1", {}, "A.P_Flag: expected true or false"},
        {"A.P_Small", "6", {}, "A.P_Small: 6 is outside the range [-5, 5]"},
        {"A.P_Small", "2.5", {}, "A.P_Small: expected an integer"},
        {"A.P_Big", "99999999999999999999", {}, "A.P_Big: expected an integer"},
        {"A.P_Ratio", "nan", {}, "A.P_Ratio: NaN and infinity are not allowed"},
        {"A.P_Ratio", "inf", {}, "A.P_Ratio: NaN and infinity are not allowed"},
        {"A.P_Ratio", "1.0001", {}, "A.P_Ratio: 1.0001 is outside the range [0, 1]"},
        {"A.P_Ratio", "1e999", {}, "A.P_Ratio: 1e999 is out of the range of a double"},
        {"A.P_Ratio", "[0.5]", {}, "A.P_Ratio: expected a single double, got a list"},
        {"A.U_Vector", "[1,2]", {}, "A.U_Vector: expected 3 numbers for a vector3, got 2"},
        {"A.U_Vector", "5", {}, "A.U_Vector: expected a list of 3 numbers"},
        {"A.U_Vector", "x", 0, "A.U_Vector[0]: expected a number, got \"x\""},
        {"A.U_Vector", "1", 3, "A.U_Vector: element [3] does not exist (vector3)"},
        {"A.P_Table", "[0,0,0,2]", {}, "A.P_Table[3]: 2 is outside the range [-1, 1]"},
        {"A.P_Mode", "Manual", {}, "A.P_Mode: \"Manual\" is not one of the values Off, On, Auto"},
        {"A.P_Mode", "3", {}, "A.P_Mode: 3 is outside the enumeration 0..3-1"},
    };
    for (const Case& c : cases) {
        Field* f = sim.findField(c.path);
        const std::string before = f->valueText();
        Result r = f->set(lit(c.value), c.element);
        EXPECT_FALSE(r) << c.path << " " << c.value;
        EXPECT_EQ(r.message.rfind(c.expected, 0), 0u) << r.message;
        EXPECT_EQ(f->valueText(), before) << c.path;
        Result forced = f->force(lit(c.value), c.element);
        EXPECT_FALSE(forced);
        EXPECT_FALSE(f->anyForced());
    }
}

// A list with one bad element changes no element at all.
TEST(Field, NeverHalfApplies) {
    TwoProbes t;
    Field* table = t.sim->findField("A.P_Table");
    ASSERT_TRUE(table->set(lit("[0.1,0.2,0.3,0.4]")));
    EXPECT_FALSE(table->set(lit("[0.9,0.9,0.9,7]")));
    EXPECT_EQ(table->valueText(), "[0.1,0.2,0.3,0.4]");
}

TEST(Field, AddressesParseWithElements) {
    auto a = parseFieldAddress("CSSAsbShadow/CSS3.CSS_P_Normal[2]");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->path, "CSSAsbShadow/CSS3.CSS_P_Normal");
    EXPECT_EQ(a->element, 2u);
    EXPECT_FALSE(parseFieldAddress("A.B[x]"));
    EXPECT_FALSE(parseFieldAddress("A.B[]"));
    EXPECT_FALSE(parseFieldAddress("A.B[1]")->path.empty());
}

TEST(Field, SteeringCommandsAreJournaledWithTheirTime) {
    TwoProbes t;
    Simulator& sim = *t.sim;
    ASSERT_TRUE(sim.execute({SteeringAction::Set, "A.P_Ratio", lit("0.25")}));
    ASSERT_TRUE(sim.run(1'000'000'000));  // runs instants 0 .. 1.0
    ASSERT_TRUE(sim.execute({SteeringAction::Force, "A.U_Vector[1]", lit("4")}));
    Result refused = sim.execute({SteeringAction::Set, "A.P_Ratio", lit("2")});
    EXPECT_FALSE(refused);
    EXPECT_FALSE(sim.execute({SteeringAction::Set, "A.Nope", lit("2")}));
    ASSERT_EQ(sim.journal().size(), 2u);  // refused commands are not journaled
    EXPECT_EQ(sim.journal()[0].time, 0);
    // After the instant at 1.0 the next instant it affects is 1.1.
    EXPECT_EQ(sim.journal()[1].time, 1'100'000'000);
    EXPECT_EQ(formatJournalEntry(sim.journal()[1]),
              "1.1       force    A.U_Vector[1]                     4");
}

}  // namespace leme
