// PythonModel (python/embed): fields declared by a script are ordinary fields, its private state
// goes into snapshots through persist/restore, and its code reloads while running (thesis 6.10).

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/journal.h"
#include "kernel/literal.h"
#include "kernel/persist.h"
#include "kernel/snapshot_file.h"
#include "tests/python/script_rig.h"

namespace leme::testing {
namespace {

// A mass on a spring, stepped exactly as models/testing/harmonic_oscillator.cpp does, in Python;
// `steps` is private script state (persist/restore) shown through an output.
const char* kOscillator = R"PY(
import math
import numpy as np

FIELDS = {
    "PyOsc_P_Stiffness": {"type": "double", "unit": "N/m", "min": 1e-12, "default": 4.0},
    "PyOsc_P_Mass": {"type": "double", "unit": "kg", "min": 1e-12, "default": 1.0},
    "PyOsc_Y_Position": {"type": "double", "unit": "m", "state": True, "default": 1.0},
    "PyOsc_Y_Velocity": {"type": "double", "unit": "m/s", "state": True},
    "PyOsc_Y_State": {"type": "vector3", "description": "position, velocity, energy"},
    "PyOsc_Y_Steps": {"type": "int64", "description": "steps since the start (private count)"},
}
DEPENDS = {"PyOsc_Y_Position": ["PyOsc_P_Stiffness", "PyOsc_P_Mass"]}
steps = 0
last = 0.0

def step(f):
    global steps, last
    dt, last = f.time - last, f.time
    w = math.sqrt(f.PyOsc_P_Stiffness / f.PyOsc_P_Mass)
    x, v = f.PyOsc_Y_Position, f.PyOsc_Y_Velocity
    f.PyOsc_Y_Position = x * math.cos(w * dt) + v / w * math.sin(w * dt)
    f.PyOsc_Y_Velocity = -x * w * math.sin(w * dt) + v * math.cos(w * dt)
    energy = 0.5 * f.PyOsc_P_Mass * f.PyOsc_Y_Velocity ** 2 + \
        0.5 * f.PyOsc_P_Stiffness * f.PyOsc_Y_Position ** 2
    f.PyOsc_Y_State[:] = [f.PyOsc_Y_Position, f.PyOsc_Y_Velocity, energy]
    steps += 1
    f.PyOsc_Y_Steps = steps

def persist(f):
    return {"steps": steps, "last": last}

def restore(f, state):
    global steps, last
    steps, last = state["steps"], state["last"]

ENTRY_POINTS = {"Step": step}
)PY";

const char* kScenario = R"(
model Spring : PythonModel
  Python_P_Script = "oscillator.py"
model Sensor : Gain
  Gain_P_Gain = 2.0
  Gain_P_Bias = 0.5
link Spring.PyOsc_Y_Position -> Sensor.Gain_U_Input
task Dynamics
  Spring.Step
  Sensor.Step
schedule Dynamics period 0.1
)";

double value(const Simulator& sim, const std::string& path, std::size_t element = 0) {
    return sim.findField(path)->elementAsDouble(element);
}

Nanoseconds at(double seconds) { return secondsToNanoseconds(seconds); }

class PythonModelTest : public ::testing::Test {
  protected:
    void SetUp() override {
        folder.write("oscillator.py", kOscillator);
        folder.write("scenario.leme", kScenario);
    }
    std::unique_ptr<Simulator> load() {
        LoadedScenario loaded = folder.load();
        EXPECT_TRUE(loaded.errors.empty()) << loaded.errors.front();
        return std::move(loaded.simulator);
    }
    ScriptFolder folder;
};

// x'' = -(k/m) x, x(0) = 1: x = cos 2t, v = -2 sin 2t, E = 2 J (k = 4, m = 1); the Gain reads
// the position through a link, 2 x + 0.5.
TEST_F(PythonModelTest, ScriptFieldsAreOrdinaryFieldsFollowingTheAnalyticSolution) {
    auto sim = load();
    ASSERT_TRUE(sim);
    const Field* position = sim->findField("Spring.PyOsc_Y_Position");
    ASSERT_TRUE(position);
    EXPECT_EQ(position->meta().unit, "m");
    EXPECT_TRUE(position->meta().state);
    EXPECT_EQ(fieldTypeName(sim->findField("Spring.PyOsc_Y_State")->type(), 3), "vector3");
    ASSERT_TRUE(sim->run(at(10.0)));
    EXPECT_NEAR(value(*sim, "Spring.PyOsc_Y_Position"), std::cos(20.0), 1e-9);
    EXPECT_NEAR(value(*sim, "Spring.PyOsc_Y_Velocity"), -2.0 * std::sin(20.0), 1e-9);
    EXPECT_NEAR(value(*sim, "Spring.PyOsc_Y_State", 2), 2.0, 1e-9);
    EXPECT_NEAR(value(*sim, "Sensor.Gain_Y_Output"), 2.0 * std::cos(20.0) + 0.5, 1e-9);
    EXPECT_EQ(value(*sim, "Spring.PyOsc_Y_Steps"), 101);  // t = 0, 0.1, ..., 10
    // Limits from the script: a set outside them is refused, naming the field.
    const Result refused =
        sim->execute({SteeringAction::Set, "Spring.PyOsc_P_Mass", *parseLiteral("-1")});
    EXPECT_FALSE(refused);
    EXPECT_NE(refused.message.find("Spring.PyOsc_P_Mass"), std::string::npos);
    // Forced, the position is what the Gain reads (thesis Fig 5.9).
    ASSERT_TRUE(
        sim->execute({SteeringAction::Force, "Spring.PyOsc_Y_Position", *parseLiteral("0")}));
    ASSERT_TRUE(sim->run(at(10.2)));
    EXPECT_DOUBLE_EQ(value(*sim, "Sensor.Gain_Y_Output"), 0.5);
}

// A snapshot restores the fields and, through persist/restore, the script's own state: the
// restored run goes on to the same bits as the original.
TEST_F(PythonModelTest, SnapshotKeepsTheScriptStateThroughItsPersistHook) {
    auto live = load();
    ASSERT_TRUE(live->run(at(5.0)));
    StateWriter snapshot;
    live->storeState(snapshot);
    ASSERT_TRUE(live->run(at(10.0)));
    auto restored = load();
    ASSERT_TRUE(restored->restoreState(snapshot.bytes().data(), snapshot.bytes().size()));
    ASSERT_TRUE(restored->run(at(10.0)));
    for (const char* path :
         {"Spring.PyOsc_Y_Position", "Spring.PyOsc_Y_Velocity", "Spring.PyOsc_Y_Steps"}) {
        EXPECT_EQ(restored->findField(path)->valueText(), live->findField(path)->valueText())
            << path;
    }
    EXPECT_EQ(value(*restored, "Spring.PyOsc_Y_Steps"), 101);
}

// Saving the file swaps the code between two instants: the field values go on (the spring
// keeps its phase), the private state carries over through persist/restore, and the journal
// has the reload with the new code's SHA-256.
TEST_F(PythonModelTest, EditingTheFileReloadsTheCodeKeepingTheFieldsAndJournalsItsHash) {
    auto sim = load();
    ASSERT_TRUE(sim->run(at(1.0)));
    std::string edited = kOscillator;
    // The new code also doubles the energy it reports: a visible change of the algorithm.
    const std::string from =
        "f.PyOsc_Y_State[:] = [f.PyOsc_Y_Position, f.PyOsc_Y_Velocity, energy]";
    edited.replace(edited.find(from), from.size(),
                   "f.PyOsc_Y_State[:] = [f.PyOsc_Y_Position, f.PyOsc_Y_Velocity, 2 * energy]");
    folder.write("oscillator.py", edited);
    letTheWatchLook();
    ASSERT_TRUE(sim->run(at(2.0)));
    EXPECT_NEAR(value(*sim, "Spring.PyOsc_Y_Position"), std::cos(4.0), 1e-9);
    EXPECT_NEAR(value(*sim, "Spring.PyOsc_Y_State", 2), 4.0, 1e-9);
    EXPECT_EQ(value(*sim, "Spring.PyOsc_Y_Steps"), 21);
    EXPECT_EQ(value(*sim, "Spring.Python_Y_Reloads"), 1);
    const std::string hash = sha256Prefix(folder.path("oscillator.py"));
    EXPECT_EQ(sim->findField("Spring.Python_Y_CodeHash")->valueText(), "\"" + hash + "\"");
    bool journaled = false;
    for (const JournalEntry& e : sim->journal()) {
        if (e.command.action != SteeringAction::Reload) continue;
        journaled = true;
        EXPECT_EQ(formatJournalEntry(e).substr(10),
                  "reload   Spring                            " + hash);
        EXPECT_GT(e.time, at(1.0));
        EXPECT_LE(e.time, at(2.0));
    }
    EXPECT_TRUE(journaled);
}

// Code that does not compile holds the run, with the file and line in the log, and the code
// that ran goes on when resumed; fixed, it comes in.
TEST_F(PythonModelTest, ASyntaxErrorHoldsTheRunAndThePreviousCodeGoesOn) {
    auto sim = load();
    std::vector<std::string> errors;
    sim->logger().addListener([&](const LogEntry& e) {
        if (e.level == LogLevel::Error) errors.push_back(e.message);
    });
    ASSERT_TRUE(sim->run(at(1.0)));
    std::string broken = kOscillator;
    broken.replace(broken.find("steps += 1"), 10, "steps += ");  // line 27 of the script
    folder.write("oscillator.py", broken);
    letTheWatchLook();
    ASSERT_TRUE(sim->run(at(5.0)));
    EXPECT_LT(sim->simulationTime(), at(5.0));  // held
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors.back().find(folder.path("oscillator.py") + ":27: SyntaxError"),
              std::string::npos)
        << errors.back();
    ASSERT_TRUE(sim->run(at(5.0)));  // resumed: the old code runs on
    EXPECT_NEAR(value(*sim, "Spring.PyOsc_Y_Position"), std::cos(10.0), 1e-9);
    EXPECT_EQ(value(*sim, "Spring.Python_Y_Reloads"), 0);
}

// Code that raises when it runs holds the run with the traceback, and the code before it is
// back until the script is fixed.
TEST_F(PythonModelTest, ARaisingReloadHoldsWithTheTracebackAndGoesBackToThePreviousCode) {
    auto sim = load();
    ASSERT_TRUE(sim->run(at(1.0)));
    std::string raising = kOscillator;
    // Raises before it changes anything (line 19 of the script).
    const std::string line = "dt, last = f.time - last, f.time";
    raising.replace(raising.find(line), line.size(), "dt, last = f.time - last, f.time / 0");
    folder.write("oscillator.py", raising);
    letTheWatchLook();
    const Result r = sim->run(at(5.0));
    ASSERT_FALSE(r);
    EXPECT_NE(r.message.find(folder.path("oscillator.py") + ":19: ZeroDivisionError"),
              std::string::npos)
        << r.message;
    EXPECT_NE(r.message.find("Traceback"), std::string::npos);
    EXPECT_NE(r.message.find("back to the code that ran before"), std::string::npos);
    ASSERT_TRUE(sim->run(at(5.0)));
    EXPECT_NEAR(value(*sim, "Spring.PyOsc_Y_Position"), std::cos(10.0), 1e-9);
}

// A restore hook that writes a field and then raises: the reload is refused and the field is as
// it was, so nothing of the refused reload is left in the state (a replay would not explain it).
TEST_F(PythonModelTest, ARefusedReloadLeavesTheFieldsAsTheyWere) {
    auto sim = load();
    ASSERT_TRUE(sim->run(at(1.0)));
    const double before = value(*sim, "Spring.PyOsc_Y_Position");
    std::string failing = kOscillator;
    const std::string hook = "    steps, last = state[\"steps\"], state[\"last\"]";
    failing.replace(failing.find(hook), hook.size(),
                    "    f.PyOsc_Y_Position = 123.0\n    raise RuntimeError(\"restore failed\")");
    folder.write("oscillator.py", failing);
    std::string loadedHash;
    auto* model = sim->findModel("Spring");
    ASSERT_NE(model, nullptr);
    const Result r = model->reloadCode("", loadedHash);
    ASSERT_FALSE(r);
    EXPECT_NE(r.message.find("restore failed"), std::string::npos) << r.message;
    EXPECT_EQ(value(*sim, "Spring.PyOsc_Y_Position"), before);  // the same bits
}

// A replayed reload names the code it ran: other code in the file is refused, naming both.
TEST_F(PythonModelTest, AReplayedReloadRefusesOtherCode) {
    auto sim = load();
    const std::string hash = sha256Prefix(folder.path("oscillator.py"));
    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal("1 reload Spring 0123456789abcdef\n2 reload Spring " + hash + "\n",
                             "replay.journal", entries, error))
        << error;
    ASSERT_TRUE(sim->execute(entries[1].command));  // the file's own code
    sim->scheduleJournal({entries[0]}, "replay.journal");
    const Result r = sim->run(at(3.0));
    ASSERT_FALSE(r);
    EXPECT_NE(r.message.find("replay.journal:1:"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(hash), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("0123456789abcdef"), std::string::npos) << r.message;
    EXPECT_FALSE(sim->execute({SteeringAction::Reload, "Sensor", {}}));  // a C++ model
}

// The code the scenario loaded is part of its identity: a snapshot (or a session) recorded with
// other code is refused, not restored into code that never ran in it. A reload while running is
// steering, journaled with its hash: the identity stays the scenario's.
TEST_F(PythonModelTest, TheScenarioCodeIsPartOfTheIdentity) {
    auto original = load();
    const std::uint64_t identity = original->identity();
    ASSERT_TRUE(original->run(at(1.0)));
    const std::vector<std::byte> snapshot = encodeSnapshot(*original);

    folder.write("oscillator.py", std::string(kOscillator) + "# an edit: other code\n");
    auto edited = load();
    EXPECT_NE(edited->identity(), identity);
    const Result refused = restoreSnapshot(*edited, snapshot, "before.lsnap");
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.message.find("snapshot of another scenario"), std::string::npos)
        << refused.message;

    ASSERT_TRUE(original->execute({SteeringAction::Reload, "Spring", {}}));
    ASSERT_TRUE(original->run(at(2.0)));
    EXPECT_EQ(original->identity(), identity);
}

// Declaration errors name the scenario line and the script's file and line.
TEST_F(PythonModelTest, ABadDeclarationNamesTheScriptFileLineAndField) {
    std::string bad = kOscillator;
    bad.replace(bad.find("\"type\": \"vector3\""), 17, "\"type\": \"vector4\"");
    folder.write("oscillator.py", bad);
    LoadedScenario loaded = folder.load();
    ASSERT_FALSE(loaded.simulator);
    ASSERT_FALSE(loaded.errors.empty());
    const std::string& e = loaded.errors.front();
    EXPECT_NE(e.find("scenario.leme:3:"), std::string::npos) << e;
    EXPECT_NE(e.find(folder.path("oscillator.py") + ":10: PyOsc_Y_State: unknown type \"vector4\""),
              std::string::npos)
        << e;
}

}  // namespace
}  // namespace leme::testing
