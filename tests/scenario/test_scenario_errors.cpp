// Every loader error is "file:line:column: error: message" and nothing is built.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace leme {

namespace {

namespace fs = std::filesystem;

class ScenarioErrors : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("leme-scenario-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
        models::registerAllModels(registry_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& text) {
        const fs::path path = dir_ / name;
        std::ofstream(path) << text;
        return path.string();
    }
    // Loads and returns the single error, relative to the test folder.
    std::string loadError(const std::string& mainFile) {
        LoadedScenario loaded = loadScenario(mainFile, registry_);
        EXPECT_FALSE(loaded.simulator);
        EXPECT_EQ(loaded.errors.size(), 1u);
        if (loaded.errors.empty()) return {};
        std::string e = loaded.errors.front();
        const std::string prefix = dir_.string() + "/";
        if (e.rfind(prefix, 0) == 0) e.erase(0, prefix.size());
        return e;
    }

    fs::path dir_;
    ModelRegistry registry_;
};

const char* kGood =
    "model Spring : HarmonicOscillator\n"
    "  Osc_P_Mass = 2\n"
    "model Probe : Gain\n"
    "link Spring.Osc_Y_Position -> Probe.Gain_U_Input\n"
    "task Main\n"
    "  Spring.Step\n"
    "  Probe.Step\n"
    "schedule Main period 0.1\n";

}  // namespace

TEST_F(ScenarioErrors, AGoodScenarioLoads) {
    LoadedScenario loaded = loadScenario(write("s.leme", kGood), registry_);
    ASSERT_TRUE(loaded.simulator) << (loaded.errors.empty() ? "" : loaded.errors[0]);
    EXPECT_EQ(loaded.simulator->state(), SimulatorState::Standby);
    EXPECT_EQ(loaded.simulator->findField("Spring.Osc_P_Mass")->valueText(), "2");
}

TEST_F(ScenarioErrors, UnknownModelType) {
    EXPECT_EQ(loadError(write("s.leme", "model X : Gain\nmodel Y : Gian\n")).substr(0, 44),
              "s.leme:2:11: error: unknown model type Gian ");
}

TEST_F(ScenarioErrors, UnknownField) {
    EXPECT_EQ(loadError(write("s.leme", "model X : Gain\n  Gain_P_Gian = 2\n")),
              "s.leme:2:3: error: unknown field X.Gain_P_Gian");
    EXPECT_EQ(loadError(write("t.leme", "model X : Gain\nset X.Nope = 1\n")),
              "t.leme:2:5: error: unknown field X.Nope");
}

TEST_F(ScenarioErrors, TypeMismatchedLink) {
    EXPECT_EQ(loadError(write("s.leme",
                              "model B : Spinner\nmodel G : Gain\n"
                              "link B.Spin_Y_BodyX_J -> G.Gain_U_Input\n")),
              "s.leme:3:1: error: cannot link B.Spin_Y_BodyX_J (vector3) to G.Gain_U_Input "
              "(double)");
}

TEST_F(ScenarioErrors, LinkToAnUnknownField) {
    EXPECT_EQ(loadError(write("s.leme", "model G : Gain\nlink G.Gain_Y_Output -> G.Nope\n")),
              "s.leme:2:25: error: unknown field G.Nope");
}

TEST_F(ScenarioErrors, DuplicateInstance) {
    write("common.leme", "model X : Gain\n");
    EXPECT_EQ(loadError(write("s.leme", "include common.leme\n\nmodel X : Counter\n")),
              "s.leme:3:7: error: duplicate instance X (first declared at " + dir_.string() +
                  "/common.leme:1)");
}

TEST_F(ScenarioErrors, BadValue) {
    EXPECT_EQ(loadError(write("s.leme", "model S : Spinner\n  Spin_P_Rate_B = [0, 0]\n")),
              "s.leme:2:19: error: S.Spin_P_Rate_B: expected 3 numbers for a vector3, got 2");
    EXPECT_EQ(loadError(write("t.leme", "model S : HarmonicOscillator\n  Osc_P_Mass =   -1\n")),
              "t.leme:2:18: error: S.Osc_P_Mass: -1 is outside the range [1e-12, inf]");
    EXPECT_EQ(loadError(write("u.leme", "model S : Counter\nforce S.Cnt_Y_Even = maybe\n")),
              "u.leme:2:22: error: S.Cnt_Y_Even: expected true or false, got \"maybe\"");
    EXPECT_EQ(loadError(write("v.leme", "model S : Counter\n  Cnt_P_Mode = [1,\n")),
              "v.leme:2:19: error: expected a number in the list");
}

TEST_F(ScenarioErrors, CycleInIncludes) {
    write("a.leme", "model A : Gain\ninclude b.leme\n");
    write("b.leme", "# b includes a again\ninclude a.leme\n");
    EXPECT_EQ(
        loadError(dir_.string() + "/a.leme"),
        "b.leme:2:9: error: include cycle: " + dir_.string() + "/a.leme is already being read");
}

TEST_F(ScenarioErrors, MissingInclude) {
    EXPECT_EQ(loadError(write("s.leme", "include nowhere.leme\n")),
              "s.leme:1:9: error: cannot open included file " + dir_.string() + "/nowhere.leme");
}

TEST_F(ScenarioErrors, UnknownStatementAndStrayIndent) {
    EXPECT_EQ(loadError(write("s.leme", "model X : Gain\nmodle Y : Gain\n")).substr(0, 47),
              "s.leme:2:1: error: unknown statement \"modle\" (e");
    EXPECT_EQ(loadError(write("t.leme", "# a comment\n   Gain_P_Gain = 1\n")),
              "t.leme:2:4: error: indented line outside a model or task block");
}

TEST_F(ScenarioErrors, UnknownEntryPointAndTask) {
    EXPECT_EQ(
        loadError(write("s.leme", "model X : Gain\ntask T\n  X.Stepp\nschedule T period 1\n")),
        "s.leme:3:3: error: unknown entry point X.Stepp");
    EXPECT_EQ(loadError(write("t.leme", "model X : Gain\nschedule Nope period 1\n")),
              "t.leme:2:10: error: unknown task Nope");
}

TEST_F(ScenarioErrors, BadScheduleAndEpoch) {
    EXPECT_EQ(loadError(write("s.leme", "model X : Gain\ntask T\n  X.Step\nschedule T period 0\n")),
              "s.leme:4:19: error: period must be greater than zero");
    EXPECT_EQ(loadError(write("t.leme", "epoch 2014-03-20 12:00\n")),
              "t.leme:1:18: error: expected: epoch YYYY-MM-DDTHH:MM:SSZ");
    EXPECT_EQ(loadError(write("u.leme", "epoch 2014-02-30T12:00:00Z\n")),
              "u.leme:1:7: error: bad UTC time \"2014-02-30T12:00:00Z\" (expected like "
              "2014-03-20T12:00:00Z)");
    // Found by tests/fuzz/fuzz_scenario: nanoseconds overflowed past 292 years from 2000.
    EXPECT_EQ(loadError(write("v.leme", "epoch 1007-03-20T12:00:00Z\n")),
              "v.leme:1:7: error: bad UTC time \"1007-03-20T12:00:00Z\" (expected like "
              "2014-03-20T12:00:00Z)");
    EXPECT_EQ(loadError(write("w.leme",
                              "epoch 2290-01-01T00:00:00Z\n"
                              "mission_start 1710-01-01T00:00:00Z\n")),
              "w.leme:2:15: error: mission_start is more than 292 years from the epoch");
}

TEST_F(ScenarioErrors, MissingFile) {
    LoadedScenario loaded = loadScenario((dir_ / "absent").string(), registry_);
    ASSERT_EQ(loaded.errors.size(), 1u);
    EXPECT_NE(loaded.errors[0].find("absent: error: cannot open scenario file"), std::string::npos);
}

// Variants: a later set wins, and unlink lets a variant rewire an input.
TEST_F(ScenarioErrors, VariantsOverrideAndRewire) {
    write("base.leme", kGood);
    LoadedScenario loaded = loadScenario(
        write("variant.leme",
              "include base.leme\nset Spring.Osc_P_Mass = 3\nmodel Other : Gain\n"
              "unlink Probe.Gain_U_Input\nlink Other.Gain_Y_Output -> Probe.Gain_U_Input\n"),
        registry_);
    ASSERT_TRUE(loaded.simulator) << loaded.errors[0];
    Simulator& sim = *loaded.simulator;
    EXPECT_EQ(sim.findField("Spring.Osc_P_Mass")->valueText(), "3");
    EXPECT_EQ(sim.linkTo(sim.findField("Probe.Gain_U_Input"))->source->path(),
              "Other.Gain_Y_Output");
}

}  // namespace leme
