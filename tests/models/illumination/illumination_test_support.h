#pragma once
// Builds a small simulator around illumination models for the tests: models added, configured,
// connected, one task at 10 Hz with the given entry points, initialised.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "kernel/literal.h"
#include "kernel/simulator.h"
#include "kernel/steering_command.h"

namespace leme::testing {

struct IlluminationBench {
    std::unique_ptr<Simulator> sim = std::make_unique<Simulator>();

    template <typename T>
    T& add(const std::string& name) {
        return static_cast<T&>(sim->addModel(std::make_unique<T>(name)));
    }
    // Configure, connect, schedule `entryPoints` every `period`, initialise.
    void start(const std::vector<std::string>& entryPoints, Nanoseconds period = 100'000'000) {
        sim->configure();
        sim->connect();
        std::vector<EntryPoint*> eps;
        for (const auto& e : entryPoints) eps.push_back(sim->findEntryPoint(e));
        auto& task = sim->scheduler().addTask("Main", eps);
        sim->scheduler().schedule(task, 0, period, -1);
        sim->initialise();
    }
    bool set(const std::string& target, const std::string& value) {
        return static_cast<bool>(sim->execute({SteeringAction::Set, target, *parseLiteral(value)}));
    }
    bool force(const std::string& target, const std::string& value) {
        return static_cast<bool>(
            sim->execute({SteeringAction::Force, target, *parseLiteral(value)}));
    }
    double value(const std::string& path, std::size_t element = 0) const {
        return sim->findField(path)->elementAsDouble(element);
    }
    // Runs the next instant (the clock moves one period).
    void runFor(Nanoseconds duration) {
        ASSERT_TRUE(static_cast<bool>(sim->run(sim->simulationTime() + duration)));
    }
};

}  // namespace leme::testing
