// The threaded scheduler (issue 17, thesis 6.13): one 10 Hz cycle of scenarios/performance (the
// 0.25 deg albedo grid) on 1 and 2 threads, and of the baseline on 1 and 2 threads (the cost of
// the threads' machinery where there is little to share). Real time per cycle: the figure that
// threads shorten.
//   build/NAME/bench/bench_scheduler --benchmark_min_time=5

#include <benchmark/benchmark.h>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace {

using namespace leme;

constexpr Nanoseconds kCycle = 100'000'000;

std::unique_ptr<Simulator> load(const std::string& scenario, std::size_t threads) {
    static ModelRegistry registry = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    ScenarioOptions options;
    options.threads = threads;
    LoadedScenario loaded =
        loadScenario(LEME_SOURCE_DIR "/scenarios/" + scenario, registry, options);
    if (!loaded.simulator) throw std::runtime_error(loaded.errors.front());
    return std::move(loaded.simulator);
}

// state.range(0) threads; one iteration is one cycle (every task once).
void BM_Cycle(benchmark::State& state, const std::string& scenario) {
    auto sim = load(scenario, static_cast<std::size_t>(state.range(0)));
    Nanoseconds t = 0;
    sim->run(t);
    for (auto _ : state) {
        t += kCycle;
        sim->run(t);
    }
    state.counters["x_real_time"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * 0.1, benchmark::Counter::kIsRate);
}
// The same cycles for every thread count (the first 600 s of the orbit): the albedo's work
// follows the spacecraft over the lit Earth, so runs of other lengths would compare other work.
BENCHMARK_CAPTURE(BM_Cycle, performance, std::string("performance"))
    ->Arg(1)
    ->Arg(2)
    ->Iterations(6000)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Cycle, baseline, std::string("baseline"))
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
