// Thermal networks on SUNDIALS (thesis 6.12, issue 15): the 500-node heated bar alone at a 1 s
// task period (its heater law included), and scenarios/thermal whole (orbit at 10 Hz, bar and
// tank every 10 s), as simulated seconds per wall second ("x_real_time"). The thesis ran the
// bar about 1x real time at 1 s and 11.6x at 10 s (Fig 6.60); the goal here is 1000x at 1 s.
//   build/release/bench/bench_thermal

#include <benchmark/benchmark.h>

#include <stdexcept>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace {

using namespace leme;

std::unique_ptr<Simulator> load(const std::string& scenario) {
    static ModelRegistry registry = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    LoadedScenario loaded = loadScenario(LEME_SOURCE_DIR "/" + scenario, registry);
    if (!loaded.simulator) throw std::runtime_error(loaded.errors.front());
    return std::move(loaded.simulator);
}

// Each iteration runs `chunk` simulated seconds; the first 1010 s (the bar cooling from its
// start at 325 °C to the heater's first switch-on) are run before timing, so the iterations see
// the heater at work: a burst of switching every 500 s or so (docs/thermal.md).
void runChunks(benchmark::State& state, Simulator& sim, double chunk) {
    Nanoseconds t = 1010 * kNanosecondsPerSecond;
    if (!sim.run(t)) state.SkipWithError("run failed");
    for (auto _ : state) {
        t += secondsToNanoseconds(chunk);
        if (!sim.run(t)) state.SkipWithError("run failed");
    }
    state.counters["x_real_time"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * chunk, benchmark::Counter::kIsRate);
}

void BM_BarAlone(benchmark::State& state, const std::string& step) {
    auto sim = load("scenarios/thermal/bar.leme");
    if (!sim->execute({SteeringAction::Set, "@BarStep", *parseLiteral(step)}))
        state.SkipWithError("cannot set @BarStep");
    runChunks(state, *sim, 100.0);
}
BENCHMARK_CAPTURE(BM_BarAlone, step_1s, std::string("1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BarAlone, step_10s, std::string("10"))->Unit(benchmark::kMillisecond);

void BM_ThermalScenario(benchmark::State& state) {
    auto sim = load("scenarios/thermal");
    runChunks(state, *sim, 100.0);
}
BENCHMARK(BM_ThermalScenario)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
