// What a Python entry point costs per call (issue 16): a script model that adds one to its input,
// beside the same model in C++, and the numpy least squares of scenarios/algorithm-experiment
// beside the C SunDet, each called through the kernel as a task calls it (inputs prepared, the
// entry point dispatched). A scenario without a Python model never starts the interpreter, and
// the kernel looks for changed code only on models that have code to reload, so the other
// models pay nothing.
//   build/release/bench/bench_python

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/scheduler.h"
#include "models/register_models.h"

namespace {

using namespace leme;

const ModelRegistry& registry() {
    static const ModelRegistry r = [] {
        ModelRegistry made;
        models::registerAllModels(made);
        return made;
    }();
    return r;
}

// A scenario of one script model and one C++ Gain, in a temporary folder.
std::unique_ptr<Simulator> tinyScenario() {
    const auto dir = std::filesystem::temp_directory_path() / "leme-bench-python";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "plus_one.py") << R"PY(
FIELDS = {"One_U_In": {"type": "double"}, "One_Y_Out": {"type": "double"}}
DEPENDS = {"One_Y_Out": ["One_U_In"]}
def step(f):
    f.One_Y_Out = f.One_U_In + 1.0
ENTRY_POINTS = {"Step": step}
)PY";
    std::ofstream(dir / "scenario.leme") << R"(
model Py : PythonModel
  Python_P_Script = "plus_one.py"
model Cpp : Gain
  Gain_P_Bias = 1.0
task T
  Py.Step
  Cpp.Step
schedule T period 0.1
)";
    LoadedScenario loaded = loadScenario((dir / "scenario.leme").string(), registry());
    if (!loaded.simulator) throw std::runtime_error(loaded.errors.front());
    return std::move(loaded.simulator);
}

void callEntryPoint(benchmark::State& state, Simulator& sim, const std::string& path) {
    EntryPoint* entry = sim.findEntryPoint(path);
    for (auto _ : state) Scheduler::dispatch(*entry);
    state.SetItemsProcessed(state.iterations());
}

void BM_PythonEntryPoint(benchmark::State& state) {
    auto sim = tinyScenario();
    callEntryPoint(state, *sim, "Py.Step");
}
BENCHMARK(BM_PythonEntryPoint);

void BM_CppEntryPoint(benchmark::State& state) {
    auto sim = tinyScenario();
    callEntryPoint(state, *sim, "Cpp.Step");
}
BENCHMARK(BM_CppEntryPoint);

std::unique_ptr<Simulator> experiment() {
    LoadedScenario loaded =
        loadScenario(LEME_SOURCE_DIR "/scenarios/algorithm-experiment", registry());
    if (!loaded.simulator) throw std::runtime_error(loaded.errors.front());
    loaded.simulator->run(1'000'000'000);  // lit sensors, real currents
    return std::move(loaded.simulator);
}

void BM_SunDetLeastSquaresNumpy(benchmark::State& state) {
    auto sim = experiment();
    callEntryPoint(state, *sim, "PySunDet.Step");
}
BENCHMARK(BM_SunDetLeastSquaresNumpy);

void BM_SunDetLeastSquaresC(benchmark::State& state) {
    auto sim = experiment();
    callEntryPoint(state, *sim, "SunDet.Step");
}
BENCHMARK(BM_SunDetLeastSquaresC);

void BM_SunDetMlpNumpy(benchmark::State& state) {
    auto sim = experiment();
    callEntryPoint(state, *sim, "PyMLP.Step");
}
BENCHMARK(BM_SunDetMlpNumpy);

void BM_SunDetMlpEigen(benchmark::State& state) {
    auto sim = experiment();
    callEntryPoint(state, *sim, "MLP.Step");
}
BENCHMARK(BM_SunDetMlpEigen);

}  // namespace

BENCHMARK_MAIN();
