// Breakpoints (thesis 6.12, Fig 6.55): every operator, entry-point rules, any/all, enable.

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace leme {

namespace {

std::unique_ptr<Simulator> testingScenario() {
    static ModelRegistry registry = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    return loadScenario(LEME_SOURCE_DIR "/scenarios/testing", registry).simulator;
}

// Runs to 20 s with one rule; returns the time it held at, or -1.
double holdTime(const std::string& ruleText, bool enabled = true) {
    auto sim = testingScenario();
    Breakpoint b{"b", {}, false, enabled};
    BreakRule rule;
    std::string error;
    EXPECT_TRUE(parseBreakRule(ruleText, rule, error)) << error;
    b.rules.push_back(rule);
    EXPECT_TRUE(sim->breakpoints().add(b, *sim));
    EXPECT_TRUE(sim->run(20'000'000'000));
    if (!sim->lastBreak()) return -1;
    EXPECT_EQ(sim->lastBreak()->rule, ruleText);
    EXPECT_EQ(sim->simulationTime(), sim->lastBreakTime());  // held at the end of that step
    return nanosecondsToSeconds(sim->lastBreakTime());
}

}  // namespace

// The testing scenario's spring: x(t) = cos(2t); the counter steps at 0.5, 1.5, ...
TEST(Breakpoints, EveryOperator) {
    EXPECT_DOUBLE_EQ(holdTime("Spring.Osc_Y_Position < 0"), 0.8);    // cos(1.6) < 0 first
    EXPECT_DOUBLE_EQ(holdTime("Spring.Osc_Y_Position <= -1"), -1);   // never exactly -1
    EXPECT_DOUBLE_EQ(holdTime("Spring.Osc_Y_Velocity > 1.9"), 2.2);  // -2 sin(4.4) = 1.905
    EXPECT_DOUBLE_EQ(holdTime("Ticks.Cnt_Y_Count >= 3"), 2.5);
    EXPECT_DOUBLE_EQ(holdTime("Ticks.Cnt_Y_Count == 5"), 4.5);
    EXPECT_DOUBLE_EQ(holdTime("Ticks.Cnt_Y_Count != 0"), 0.5);
    EXPECT_DOUBLE_EQ(holdTime("Spring.Osc_Y_Position crosses 0.5"), 0.6);  // cos(1.2) = 0.36
    EXPECT_DOUBLE_EQ(holdTime("Ticks.Cnt_Y_Even changes"), 0.5);
    EXPECT_DOUBLE_EQ(holdTime("Ticks.Step runs"), 0.5);
    EXPECT_DOUBLE_EQ(holdTime("Body.Spin_Y_Attitude[2] > 0.5"), 10.5);  // sin(0.05 t) > 0.5
    EXPECT_DOUBLE_EQ(holdTime("Body.Spin_Y_Attitude changes"), 0.1);
    EXPECT_DOUBLE_EQ(holdTime("Ticks.Cnt_Y_Even == false"), 0.5);
    EXPECT_DOUBLE_EQ(holdTime("Ticks.Step runs", false), -1);  // disabled
}

TEST(Breakpoints, AnyAndAllAndResume) {
    auto sim = testingScenario();
    BreakRule low, counted;
    std::string error;
    ASSERT_TRUE(parseBreakRule("Spring.Osc_Y_Position < -0.9", low, error));
    ASSERT_TRUE(parseBreakRule("Ticks.Cnt_Y_Count >= 3", counted, error));
    ASSERT_TRUE(sim->breakpoints().add({"both", {low, counted}, true, true}, *sim));
    ASSERT_TRUE(sim->run(20'000'000'000));
    ASSERT_TRUE(sim->lastBreak());
    // Both first hold together at t = 4.5 (cos(9.0) = -0.911, count 5 at 4.5).
    EXPECT_EQ(sim->lastBreakTime(), 4'500'000'000);
    EXPECT_EQ(sim->lastBreak()->rule, "all of its rules");
    // Disabled, it lets the run go on to the end.
    sim->clearLastBreak();
    ASSERT_TRUE(sim->breakpoints().setEnabled("both", false));
    ASSERT_TRUE(sim->run(20'000'000'000));
    EXPECT_FALSE(sim->lastBreak());
    EXPECT_EQ(sim->simulationTime(), 20'000'000'000);
}

TEST(Breakpoints, BadRulesAreRefused) {
    auto sim = testingScenario();
    BreakRule rule;
    std::string error;
    EXPECT_FALSE(parseBreakRule("Spring.Osc_Y_Position >> 1", rule, error));
    EXPECT_FALSE(parseBreakRule("Spring.Osc_Y_Position > 1.5x", rule, error));
    EXPECT_FALSE(parseBreakRule("Spring.Osc_Y_Position > 1 2", rule, error));
    // A name compares only with an enumeration that has it.
    ASSERT_TRUE(parseBreakRule("Spring.Osc_Y_Position > x", rule, error));
    Result named = sim->breakpoints().add({"x", {rule}, false, true}, *sim);
    EXPECT_FALSE(named);
    EXPECT_NE(named.message.find("x is not a number"), std::string::npos) << named.message;
    ASSERT_TRUE(parseBreakRule("Body.Spin_Y_Attitude > 0", rule, error));
    Result r = sim->breakpoints().add({"v", {rule}, false, true}, *sim);
    EXPECT_FALSE(r);
    EXPECT_NE(r.message.find("compare one element"), std::string::npos);
    ASSERT_TRUE(parseBreakRule("Nobody.Here > 0", rule, error));
    EXPECT_FALSE(sim->breakpoints().add({"n", {rule}, false, true}, *sim));
}

}  // namespace leme

namespace leme {
namespace {

// A breakpoint fires when its condition comes true, and again only after it was false: resuming
// from a hit runs on (thesis 6.12 resumes after each breakpoint), and so does a snapshot taken at
// the hit, which keeps that memory.
TEST(Breakpoints, AHitFiresOnceUntilTheConditionIsFalseAgain) {
    auto sim = testingScenario();
    BreakRule rule;
    std::string error;
    // x = cos(2t): below -0.5 from t = pi/3 (1.047) to 2 pi/3 (2.094), and again from 4.19.
    ASSERT_TRUE(parseBreakRule("Spring.Osc_Y_Position < -0.5", rule, error)) << error;
    ASSERT_TRUE(sim->breakpoints().add({"low", {rule}, false, true}, *sim));
    ASSERT_TRUE(sim->run(secondsToNanoseconds(10)));
    ASSERT_TRUE(sim->lastBreak());
    EXPECT_EQ(sim->lastBreakTime(), secondsToNanoseconds(1.1));
    StateWriter atHit;
    sim->storeState(atHit);
    sim->clearLastBreak();
    ASSERT_TRUE(sim->run(secondsToNanoseconds(10)));
    ASSERT_TRUE(sim->lastBreak());
    EXPECT_EQ(sim->lastBreakTime(), secondsToNanoseconds(4.2));  // the next time it comes true

    auto restored = testingScenario();
    ASSERT_TRUE(restored->restoreState(atHit.bytes().data(), atHit.bytes().size()));
    ASSERT_TRUE(restored->run(secondsToNanoseconds(10)));
    ASSERT_TRUE(restored->lastBreak());
    EXPECT_EQ(restored->lastBreakTime(), secondsToNanoseconds(4.2));
}

TEST(Breakpoints, AnEnumerationComparesWithItsNames) {
    auto sim = testingScenario();
    BreakRule rule;
    std::string error;
    ASSERT_TRUE(parseBreakRule("Ticks.Cnt_P_Mode == Sideways", rule, error)) << error;
    Result refused = sim->breakpoints().add({"mode", {rule}, false, true}, *sim);
    EXPECT_FALSE(refused);
    EXPECT_NE(refused.message.find("is not one of the values Up, Down, Paused"), std::string::npos)
        << refused.message;
    ASSERT_TRUE(parseBreakRule("Ticks.Cnt_P_Mode == Down", rule, error)) << error;
    ASSERT_TRUE(sim->breakpoints().add({"mode", {rule}, false, true}, *sim));
    ASSERT_TRUE(sim->run(secondsToNanoseconds(2)));
    EXPECT_FALSE(sim->lastBreak());  // counting up
    ASSERT_TRUE(sim->execute({SteeringAction::Set, "Ticks.Cnt_P_Mode", *parseLiteral("Down")}));
    ASSERT_TRUE(sim->run(secondsToNanoseconds(5)));
    ASSERT_TRUE(sim->lastBreak());
    EXPECT_EQ(sim->lastBreak()->rule, "Ticks.Cnt_P_Mode == Down");
}

}  // namespace
}  // namespace leme
