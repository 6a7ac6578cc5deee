#pragma once
// Builds a ready simulator (Standby, time 0) from a scenario folder or file, running the
// lifecycle Publish -> Configure -> Connect -> Initialise with the scenario's parameters, links,
// schedule and forcings. Every error names file:line:column.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kernel/calendar.h"
#include "kernel/simulator.h"

namespace leme {

class ModelRegistry;

struct ScenarioOptions {
    std::optional<TaiNanoseconds> epoch;  // overrides the scenario's epoch
    std::optional<std::size_t> threads;   // overrides the scenario's thread count
};

struct LoadedScenario {
    std::unique_ptr<Simulator> simulator;  // null when there are errors
    std::vector<std::string> errors;
    std::string mainFile;
    std::vector<std::string> files;
};

// A folder means its scenario.leme.
std::string scenarioMainFile(const std::string& folderOrFile);

LoadedScenario loadScenario(const std::string& folderOrFile, const ModelRegistry& registry,
                            const ScenarioOptions& options = {});

}  // namespace leme
