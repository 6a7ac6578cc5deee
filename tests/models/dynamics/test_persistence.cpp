// store()/restore() of the dynamics models (kernel/persist.h, SMP2 IPersist): a run restored from
// a snapshot continues bit-identically to the run it was taken from.

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "kernel/persist.h"
#include "models/dynamics/gps.h"
#include "models/dynamics/gyro.h"
#include "models/dynamics/reaction_wheels.h"
#include "models/dynamics/sc_dynamics.h"
#include "models/dynamics/star_tracker.h"
#include "tests/models/dynamics/dynamics_rig.h"

namespace leme {

namespace {

const char* const kModels[] = {"RW", "SC", "Gyro", "STR", "GPS"};

// The closed loop of the dynamics models: wheels drive the body, sensors read it.
struct LoopRig : testing::DynamicsRig {
    LoopRig(const std::string& solver, Nanoseconds period) {
        add<models::ReactionWheels>("RW");
        add<models::SCDynamics>("SC");
        add<models::Gyro>("Gyro");
        add<models::StarTracker>("STR");
        add<models::Gps>("GPS");
        set("SC.SCDyn_P_Solver", solver);
        set("SC.SCDyn_P_Inertia", "[12,0.5,-0.3, 0.5,15,0.2, -0.3,0.2,9]");
        set("SC.SCDyn_Y_Rate_B", "[0.02,-0.03,0.05]");
        set("SC.SCDyn_P_Eccentricity", "0.1");
        set("RW.RW_U_TorqueCommand_B", "[0.01,-0.02,0.03]");
        link("RW.RW_Y_ReactionTorque_B", "SC.SCDyn_U_Torque_B");
        link("RW.RW_Y_Momentum_B", "SC.SCDyn_U_WheelMomentum_B");
        link("SC.SCDyn_Y_Rate_B", "Gyro.Gyro_U_Rate_B");
        link("SC.SCDyn_Y_Attitude_J", "STR.STR_U_Attitude_J");
        link("SC.SCDyn_Y_Position_J", "GPS.GPS_U_Position_J");
        link("SC.SCDyn_Y_Velocity_J", "GPS.GPS_U_Velocity_J");
        start({"RW.Step", "SC.Step", "Gyro.Step", "STR.Step", "GPS.Step"}, period);
    }

    // What the kernel's snapshot will hold: the state fields' bytes, then each model's store().
    struct Snapshot {
        std::vector<std::vector<std::byte>> fields;
        std::vector<std::vector<std::byte>> models;
    };
    std::vector<Field*> stateFields() const {
        std::vector<Field*> out;
        for (Field* f : sim.fields())
            if (f->meta().state) out.push_back(f);
        return out;
    }
    Snapshot take() const {
        Snapshot s;
        for (const Field* f : stateFields())
            s.fields.emplace_back(f->data(), f->data() + f->byteSize());
        for (const char* m : kModels) {
            StateWriter writer;
            sim.findModel(m)->store(writer);
            s.models.push_back(writer.bytes());
        }
        return s;
    }
    void restore(const Snapshot& s) {
        const std::vector<Field*> fields = stateFields();
        ASSERT_EQ(fields.size(), s.fields.size());
        for (std::size_t i = 0; i < fields.size(); ++i)
            std::memcpy(fields[i]->data(), s.fields[i].data(), s.fields[i].size());
        for (std::size_t i = 0; i < std::size(kModels); ++i) {
            StateReader reader(s.models[i].data(), s.models[i].size());
            sim.findModel(kModels[i])->restore(reader);
            EXPECT_TRUE(reader.atEnd()) << kModels[i] << " left bytes unread";
        }
    }
    // Every published value's bytes, to compare two runs bit for bit.
    std::vector<std::byte> everything() const {
        std::vector<std::byte> out;
        for (const Field* f : sim.fields())
            out.insert(out.end(), f->data(), f->data() + f->byteSize());
        return out;
    }
};

class Persistence : public ::testing::TestWithParam<const char*> {};

}  // namespace

// Run A to 30 s, snapshot, continue to 60 s. Run B differently up to 30 s (twice the rate, so its
// generators have drawn twice as many numbers and its integrators took other steps), restore A's
// snapshot, go back to A's rate and continue to 60 s: every field must match A bit for bit.
TEST_P(Persistence, ARestoredRunContinuesBitIdentically) {
    LoopRig a(GetParam(), 100'000'000);
    LoopRig b(GetParam(), 50'000'000);
    ASSERT_TRUE(a.runTo(30.0));
    ASSERT_TRUE(b.runTo(30.0));
    ASSERT_NE(a.everything(), b.everything()) << "B must start from a different state";
    const LoopRig::Snapshot snapshot = a.take();
    b.restore(snapshot);
    ASSERT_TRUE(b.sim.scheduler().reschedule(b.event, secondsToNanoseconds(30.1), 100'000'000));
    ASSERT_TRUE(a.runTo(60.0));
    ASSERT_TRUE(b.runTo(60.0));
    EXPECT_EQ(a.everything(), b.everything());
    EXPECT_NE(a.value("Gyro.Gyro_Y_Rate_B"), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Solvers, Persistence, ::testing::Values("RK4", "CVODE"));

}  // namespace leme
