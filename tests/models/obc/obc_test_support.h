#pragma once
// Helpers the on-board software tests share: loading a scenario with every model registered,
// reading and steering fields by path, and running to a time in seconds.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "kernel/literal.h"
#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/simulator.h"
#include "models/register_models.h"

namespace leme::obc_test {

inline const ModelRegistry& registry() {
    static const ModelRegistry instance = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    return instance;
}

inline std::unique_ptr<Simulator> loadScenarioFolder(const std::string& folder) {
    LoadedScenario loaded = loadScenario(std::string(LEME_SOURCE_DIR) + "/" + folder, registry());
    EXPECT_TRUE(loaded.errors.empty()) << (loaded.errors.empty() ? "" : loaded.errors.front());
    return std::move(loaded.simulator);
}

inline Nanoseconds seconds(double s) { return static_cast<Nanoseconds>(std::llround(s * 1e9)); }

// The value readers see (forcing included).
inline double value(const Simulator& sim, const std::string& path, std::size_t element = 0) {
    const Field* field = sim.findField(path);
    EXPECT_NE(field, nullptr) << path;
    return field == nullptr ? std::nan("") : field->elementAsDouble(element);
}

inline Result steer(Simulator& sim, SteeringAction action, const std::string& path,
                    const std::string& text = "") {
    SteeringCommand command{action, path, {}};
    if (!text.empty()) command.value = *parseLiteral(text);
    return sim.execute(command);
}

inline void setField(Simulator& sim, const std::string& path, const std::string& text) {
    const Result r = steer(sim, SteeringAction::Set, path, text);
    ASSERT_TRUE(r) << path << ": " << r.message;
}

inline void forceField(Simulator& sim, const std::string& path, const std::string& text) {
    const Result r = steer(sim, SteeringAction::Force, path, text);
    ASSERT_TRUE(r) << path << ": " << r.message;
}

inline void unforceField(Simulator& sim, const std::string& path) {
    const Result r = steer(sim, SteeringAction::Unforce, path);
    ASSERT_TRUE(r) << path << ": " << r.message;
}

// The scenario tests fly the full baseline; a 10 deg x 10 deg albedo grid keeps them fast.
inline void coarseAlbedo(Simulator& sim) {
    setField(sim, "Albedo.Albedo_P_LatResolution", "0.17453292519943295");
    setField(sim, "Albedo.Albedo_P_LonResolution", "0.17453292519943295");
}

inline void noAlbedo(Simulator& sim) {
    coarseAlbedo(sim);
    setField(sim, "Albedo.Albedo_P_Table", "Uniform");
    setField(sim, "Albedo.Albedo_P_UniformReflectivity", "0");
}

inline double degrees(double radians) { return radians * 180.0 / 3.14159265358979323846; }

}  // namespace leme::obc_test
