#pragma once
// Small models and helpers the kernel tests share.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "kernel/literal.h"
#include "kernel/model.h"
#include "kernel/model_registry.h"
#include "kernel/simulator.h"
#include "models/register_models.h"

namespace leme::testing {

// One field of every type, with ranges, and a Step that copies Input to Output.
class Probe : public Model {
  public:
    using Model::Model;
    void publish(Publisher& p) override {
        p.field("P_Flag", flag, {.kind = FieldKind::Parameter});
        p.field("P_Small", small, {.kind = FieldKind::Parameter, .min = -5, .max = 5});
        p.field("P_Big", big, {.kind = FieldKind::Parameter});
        p.field("P_Ratio", ratio, {.unit = "-", .kind = FieldKind::Parameter, .min = 0, .max = 1});
        p.field("U_Input", input, {.kind = FieldKind::Input});
        p.field("Y_Output", output, {.kind = FieldKind::Output});
        p.field("U_Vector", vectorIn, {.unit = "m", .kind = FieldKind::Input});
        p.field("Y_Vector", vectorOut, {.unit = "m", .kind = FieldKind::Output});
        p.field("Y_Quaternion", quaternion, {.kind = FieldKind::Output, .state = true});
        p.array("P_Table", table, {.kind = FieldKind::Parameter, .min = -1, .max = 1});
        p.enumeration("P_Mode", mode,
                      {.kind = FieldKind::Parameter, .enumNames = {"Off", "On", "Auto"}});
        p.entryPoint(
            "Step", [this] { step(); }, "copy inputs to outputs");
    }
    void step() {
        ++steps;
        output = input;
        vectorOut = vectorIn;
        seenInput = input;
    }

    bool flag = false;
    std::int32_t small = 0;
    std::int64_t big = 0;
    double ratio = 0.5;
    double input = 0.0;
    double output = 0.0;
    Eigen::Vector3d vectorIn{0, 0, 0};
    Eigen::Vector3d vectorOut{0, 0, 0};
    Eigen::Quaterniond quaternion{Eigen::Quaterniond::Identity()};
    std::array<double, 4> table{0, 0, 0, 0};
    std::int32_t mode = 0;
    double seenInput = 0.0;
    int steps = 0;
};

inline Literal lit(const std::string& text) { return *parseLiteral(text); }

// Every model type Leme has, registered once (what the applications load scenarios with).
inline const ModelRegistry& allModels() {
    static const ModelRegistry registry = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    return registry;
}

// A simulator with producer A and consumer B (both Probes), A.Y_Output -> B.U_Input and
// A.Y_Vector -> B.U_Vector, task A then B every 0.1 s. Returned in Standby.
struct TwoProbes {
    std::unique_ptr<Simulator> sim = std::make_unique<Simulator>();
    Probe* a = nullptr;
    Probe* b = nullptr;

    TwoProbes() {
        a = static_cast<Probe*>(&sim->addModel(std::make_unique<Probe>("A")));
        b = static_cast<Probe*>(&sim->addModel(std::make_unique<Probe>("B")));
        sim->configure();
        sim->addLink("A.Y_Output", "B.U_Input");
        sim->addLink("A.Y_Vector", "B.U_Vector");
        sim->connect();
        auto& task = sim->scheduler().addTask(
            "Main", {sim->findEntryPoint("A.Step"), sim->findEntryPoint("B.Step")});
        sim->scheduler().schedule(task, 0, 100'000'000, -1);
        sim->initialise();
    }
};

}  // namespace leme::testing
