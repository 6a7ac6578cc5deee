#include "remote/headless_simulation.h"

#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace leme::remote {

HeadlessSimulation::HeadlessSimulation() { models::registerAllModels(registry_); }

HeadlessSimulation::~HeadlessSimulation() { stop(); }

std::vector<std::string> HeadlessSimulation::load(const std::string& scenario) {
    LoadedScenario loaded = loadScenario(scenario, registry_);
    if (!loaded.simulator)
        return loaded.errors.empty() ? std::vector<std::string>{scenario + ": cannot load"}
                                     : loaded.errors;
    simulator_ = std::move(loaded.simulator);
    simulator_->addInstantObserver([this](Nanoseconds time) {
        if (holdAt_ && time >= *holdAt_) {
            holdAt_.reset();
            simulator_->post(ControlCommand{RunRequest::Hold, std::nullopt});
        }
    });
    return {};
}

void HeadlessSimulation::holdAt(Nanoseconds time) { holdAt_ = time; }

void HeadlessSimulation::start() {
    thread_ = std::thread([this] {
        if (Result r = simulator_->serve(); !r) simulator_->logger().error("Simulator", r.message);
    });
}

void HeadlessSimulation::stop() {
    if (!thread_.joinable()) return;
    simulator_->post(ControlCommand{RunRequest::Exit, std::nullopt});
    thread_.join();
}

}  // namespace leme::remote
