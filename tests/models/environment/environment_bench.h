#pragma once
// A simulator the environment tests assemble by hand: models added, linked, one task of their
// Step entry points at a fixed period, and typed reads of fields by path.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kernel/calendar.h"
#include "kernel/field.h"
#include "kernel/literal.h"
#include "kernel/model.h"
#include "kernel/simulator.h"
#include "kernel/steering_command.h"
#include "kernel/time_keeper.h"

namespace leme::testing {

// Feeds the models under test: positions and an attitude the test writes directly.
class Source : public Model {
  public:
    using Model::Model;
    void publish(Publisher& p) override {
        p.field("Y_SunPosition_J", sunPosition, {.unit = "m", .kind = FieldKind::Output});
        p.field("Y_Position_J", position, {.unit = "m", .kind = FieldKind::Output});
        p.field("Y_Vector", vector, {.kind = FieldKind::Output});
        p.field("Y_Attitude_J", attitude, {.kind = FieldKind::Output});
        p.entryPoint(
            "Step", [] {}, "outputs are written by the test");
    }
    Eigen::Vector3d sunPosition{1.495978707e11, 0.0, 0.0};
    Eigen::Vector3d position{7078137.0, 0.0, 0.0};
    Eigen::Vector3d vector{0.0, 0.0, 0.0};
    Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};
};

class EnvironmentBench {
  public:
    // Adds a model whose Step joins the task, in the order of adding.
    template <typename T, typename... Args>
    T& add(const std::string& name, Args&&... args) {
        auto model = std::make_unique<T>(name, std::forward<Args>(args)...);
        T& ref = *model;
        sim.addModel(std::move(model));
        steps_.push_back(name + ".Step");
        return ref;
    }
    // Configure, link ("A.Y_x" -> "B.U_x"), connect, schedule every Step in the order the models
    // were added, at `period`, and initialise at the epoch (UTC text).
    void start(const std::vector<std::pair<std::string, std::string>>& links,
               Nanoseconds period = 100'000'000,
               const std::string& epochUtc = "2014-03-20T12:00:00Z") {
        sim.timeKeeper().setEpoch(*parseUtc(epochUtc));
        sim.configure();
        for (const auto& [from, to] : links) {
            if (Result r = sim.addLink(from, to); !r) throw std::runtime_error(r.message);
        }
        sim.connect();
        std::vector<EntryPoint*> entries;
        for (const auto& path : steps_) entries.push_back(sim.findEntryPoint(path));
        auto& task = sim.scheduler().addTask("Environment", entries);
        sim.scheduler().schedule(task, 0, period, -1);
        sim.initialise();
    }
    bool run(double seconds) { return static_cast<bool>(sim.run(secondsToNanoseconds(seconds))); }
    double value(const std::string& path, std::size_t element = 0) const {
        return field(path).elementAsDouble(element);
    }
    Eigen::Vector3d vector(const std::string& path) const {
        const Field& f = field(path);
        return {f.elementAsDouble(0), f.elementAsDouble(1), f.elementAsDouble(2)};
    }
    bool execute(SteeringAction action, const std::string& target, const std::string& value) {
        return static_cast<bool>(sim.execute({action, target, *parseLiteral(value)}));
    }

    Simulator sim;

  private:
    const Field& field(const std::string& path) const {
        const Field* f = sim.findField(path);
        if (!f) throw std::runtime_error("no field " + path);
        return *f;
    }
    std::vector<std::string> steps_;
};

}  // namespace leme::testing
