#pragma once
// A small simulator for the dynamics tests: models added by type, parameters set by their text
// values (as a scenario or a user sets them), links, and one task of entry points at a period.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kernel/scheduler.h"
#include "kernel/simulator.h"
#include "kernel/time_keeper.h"
#include "tests/test_support.h"

namespace leme::testing {

class DynamicsRig {
  public:
    template <typename T>
    T& add(const std::string& name) {
        return static_cast<T&>(sim.addModel(std::make_unique<T>(name)));
    }
    // Before start: a configuration value; after: a steering command applied before the next
    // instant.
    void set(const std::string& path, const std::string& text) {
        if (started_) {
            const Result r = sim.execute({SteeringAction::Set, path, lit(text)});
            EXPECT_TRUE(r) << path << ": " << r.message;
            return;
        }
        Field* field = sim.findField(path);
        ASSERT_NE(field, nullptr) << path;
        const Result r = field->set(lit(text));
        EXPECT_TRUE(r) << path << ": " << r.message;
    }
    void link(std::string from, std::string to) {
        links_.emplace_back(std::move(from), std::move(to));
    }

    // Builds the simulator: Configure, links, Connect, one task at `period`, Initialise.
    void start(const std::vector<std::string>& entryPoints, Nanoseconds period) {
        sim.configure();
        for (const auto& [from, to] : links_) {
            const Result r = sim.addLink(from, to);
            EXPECT_TRUE(r) << from << " -> " << to << ": " << r.message;
        }
        sim.connect();
        std::vector<EntryPoint*> eps;
        for (const auto& e : entryPoints) {
            eps.push_back(sim.findEntryPoint(e));
            EXPECT_NE(eps.back(), nullptr) << e;
        }
        event = sim.scheduler().schedule(sim.scheduler().addTask("Main", eps), 0, period, -1);
        sim.initialise();
        started_ = true;
    }

    ::testing::AssertionResult runTo(double seconds) {
        const Result r = sim.run(secondsToNanoseconds(seconds));
        if (!r) return ::testing::AssertionFailure() << r.message;
        return ::testing::AssertionSuccess();
    }

    double value(const std::string& path, std::size_t element = 0) const {
        const Field* field = sim.findField(path);
        EXPECT_NE(field, nullptr) << path;
        return field ? field->elementAsDouble(element) : 0.0;
    }
    Eigen::Vector3d vector(const std::string& path) const {
        return {value(path, 0), value(path, 1), value(path, 2)};
    }
    // Quaternion fields are stored x, y, z, w.
    Eigen::Quaterniond quaternion(const std::string& path) const {
        return {value(path, 3), value(path, 0), value(path, 1), value(path, 2)};
    }

    Simulator sim;
    EventId event = 0;

  private:
    std::vector<std::pair<std::string, std::string>> links_;
    bool started_ = false;
};

}  // namespace leme::testing
