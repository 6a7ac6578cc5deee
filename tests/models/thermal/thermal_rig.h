#pragma once
// A loaded scenario for the thermal tests: from a file of the repository (scenarios/thermal, its
// bar.leme or tank.leme) or from text written to a scratch file, with steering by text and
// values by path, as a user would drive it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/simulator.h"
#include "models/register_models.h"
#include "tests/test_support.h"

namespace leme::testing {

inline const ModelRegistry& thermalRegistry() {
    static const ModelRegistry registry = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    return registry;
}

inline std::string repositoryPath(const std::string& relative) {
    return std::string(LEME_SOURCE_DIR) + "/" + relative;
}

// A scratch folder per test, removed at the end.
class ScratchFolder {
  public:
    ScratchFolder() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = std::filesystem::temp_directory_path() /
               ("leme-thermal-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" +
                info->name());
        std::filesystem::create_directories(dir_);
    }
    ~ScratchFolder() { std::filesystem::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) const {
        const auto path = dir_ / name;
        std::ofstream(path) << text;
        return path.string();
    }
    std::string path() const { return dir_.string(); }

  private:
    std::filesystem::path dir_;
};

class ThermalRig {
  public:
    explicit ThermalRig(const std::string& scenario) {
        LoadedScenario loaded = loadScenario(scenario, thermalRegistry());
        errors = loaded.errors;
        sim = std::move(loaded.simulator);
    }
    bool ok() const { return sim != nullptr; }
    std::string firstError() const { return errors.empty() ? "" : errors.front(); }

    // A steering command as the journal writes it: "set Tank.Thermal_P_Emissivity 0.6".
    Result command(SteeringAction action, const std::string& target, const std::string& value) {
        SteeringCommand c{action, target, {}};
        if (!value.empty()) c.value = lit(value);
        return sim->execute(c);
    }
    void set(const std::string& target, const std::string& value) {
        const Result r = command(SteeringAction::Set, target, value);
        EXPECT_TRUE(r) << "set " << target << " " << value << ": " << r.message;
    }
    void force(const std::string& target, const std::string& value) {
        const Result r = command(SteeringAction::Force, target, value);
        EXPECT_TRUE(r) << "force " << target << " " << value << ": " << r.message;
    }
    void reschedule(const std::string& task, double period) {
        SteeringCommand c{SteeringAction::Reschedule, task, {}};
        c.period = secondsToNanoseconds(period);
        const Result r = sim->execute(c);
        EXPECT_TRUE(r) << "reschedule " << task << ": " << r.message;
    }
    ::testing::AssertionResult runTo(double seconds) {
        const Result r = sim->run(secondsToNanoseconds(seconds));
        if (!r) return ::testing::AssertionFailure() << r.message;
        return ::testing::AssertionSuccess();
    }
    double value(const std::string& path, std::size_t element = 0) const {
        const Field* f = sim->findField(path);
        EXPECT_NE(f, nullptr) << path;
        return f ? f->elementAsDouble(element) : std::nan("");
    }
    // Calls `f(t)` after every instant (t in seconds).
    void observe(std::function<void(double)> f) {
        sim->addInstantObserver([f = std::move(f)](Nanoseconds t) { f(nanosecondsToSeconds(t)); });
    }

    std::unique_ptr<Simulator> sim;
    std::vector<std::string> errors;
};

}  // namespace leme::testing
