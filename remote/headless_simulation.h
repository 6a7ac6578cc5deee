#pragma once
// A scenario running on a thread of its own, held until told otherwise, as the workbench runs
// it (app/gui/simulation_worker.*) but without Qt: for leme-cli serve and the remote tests.

#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kernel/model_registry.h"
#include "kernel/simulator.h"

namespace leme::remote {

class HeadlessSimulation {
  public:
    HeadlessSimulation();
    ~HeadlessSimulation();  // asks the loop to exit and joins
    HeadlessSimulation(const HeadlessSimulation&) = delete;
    HeadlessSimulation& operator=(const HeadlessSimulation&) = delete;

    // Loads `scenario`; on failure returns the errors (file:line:column: error: ...).
    std::vector<std::string> load(const std::string& scenario);
    Simulator& simulator() { return *simulator_; }
    // Holds the run at the first instant at or after `time` (every instant up to it runs).
    void holdAt(Nanoseconds time);
    // Starts the loop on its thread (held until a Run request).
    void start();
    // Exits the loop and joins: afterwards the simulator may be read from this thread.
    void stop();

  private:
    ModelRegistry registry_;
    std::unique_ptr<Simulator> simulator_;
    std::optional<Nanoseconds> holdAt_;  // read on the simulation thread once started
    std::thread thread_;
};

}  // namespace leme::remote
