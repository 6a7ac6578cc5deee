// The baseline spacecraft: cost of one 10 Hz cycle (issue 3), snapshot store/restore (issue 5),
// session recording size and seek time (issue 5).
//   build/release/bench/bench_baseline

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/session_history.h"
#include "kernel/session_recorder.h"
#include "kernel/snapshot_file.h"
#include "models/register_models.h"

namespace {

using namespace leme;
namespace fs = std::filesystem;

constexpr Nanoseconds kCycle = 100'000'000;

std::unique_ptr<Simulator> baseline(const std::string& albedoGrid = {}) {
    static ModelRegistry registry = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    LoadedScenario loaded = loadScenario(LEME_SOURCE_DIR "/scenarios/baseline", registry);
    if (!loaded.simulator) throw std::runtime_error(loaded.errors.front());
    if (albedoGrid == "10x10") {
        const std::string tenDegrees = "0.17453292519943295";
        loaded.simulator->execute(
            {SteeringAction::Set, "Albedo.Albedo_P_LatResolution", *parseLiteral(tenDegrees)});
        loaded.simulator->execute(
            {SteeringAction::Set, "Albedo.Albedo_P_LonResolution", *parseLiteral(tenDegrees)});
    }
    return std::move(loaded.simulator);
}

// One cycle = every task of the baseline once (the 10 Hz step). The figure to compare with the
// thesis's ~60 ms and the 0.1 ms target is the time per iteration.
void BM_BaselineCycle(benchmark::State& state, const std::string& grid) {
    auto sim = baseline(grid);
    Nanoseconds t = 0;
    sim->run(t);
    for (auto _ : state) {
        t += kCycle;
        sim->run(t);
    }
    state.counters["x_real_time"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * 0.1, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_BaselineCycle, albedo_1x5deg, std::string())->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BaselineCycle, albedo_10x10deg, std::string("10x10"))
    ->Unit(benchmark::kMicrosecond);

void BM_SnapshotStore(benchmark::State& state) {
    auto sim = baseline();
    sim->run(60 * kNanosecondsPerSecond);
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto snapshot = encodeSnapshot(*sim);
        bytes = snapshot.size();
        benchmark::DoNotOptimize(snapshot.data());
    }
    state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_SnapshotStore)->Unit(benchmark::kMillisecond);

void BM_SnapshotStoreFile(benchmark::State& state) {
    auto sim = baseline();
    sim->run(60 * kNanosecondsPerSecond);
    const std::string path = (fs::temp_directory_path() / "leme-bench.snap").string();
    for (auto _ : state) storeSnapshotFile(*sim, path);
}
BENCHMARK(BM_SnapshotStoreFile)->Unit(benchmark::kMillisecond);

void BM_SnapshotRestore(benchmark::State& state) {
    auto sim = baseline();
    sim->run(60 * kNanosecondsPerSecond);
    const auto snapshot = encodeSnapshot(*sim);
    sim->run(120 * kNanosecondsPerSecond);
    for (auto _ : state) {
        if (!restoreSnapshot(*sim, snapshot, "bench")) state.SkipWithError("restore failed");
    }
}
BENCHMARK(BM_SnapshotRestore)->Unit(benchmark::kMillisecond);

// Records two simulated hours with the 10x10 deg grid, reports the bytes per simulated day, then
// times random seeks in the recording.
void BM_SessionSeek(benchmark::State& state) {
    const fs::path dir = fs::temp_directory_path() / "leme-bench-session";
    fs::remove_all(dir);
    auto sim = baseline("10x10");
    Session session;
    Session::create(dir.string(), LEME_SOURCE_DIR "/scenarios/baseline", std::nullopt,
                    sim->identity(), session);
    constexpr Nanoseconds kRecorded = 2 * 3600 * kNanosecondsPerSecond;
    {
        SessionRecorder recorder(*sim, session, {"0", "", 0, 0, "bench"});
        recorder.start();
        sim->run(kRecorded);
        recorder.finish();
    }
    std::uintmax_t bytes = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (entry.is_regular_file()) bytes += entry.file_size();
    }
    SessionHistory history;
    Session opened;
    Session::open(dir.string(), opened);
    history.open(opened, "0");
    std::mt19937_64 random(7);
    std::uniform_int_distribution<Nanoseconds> when(0, kRecorded);
    for (auto _ : state) {
        auto frame = history.frameAt(when(random));
        benchmark::DoNotOptimize(frame);
    }
    state.counters["MB_per_day"] = static_cast<double>(bytes) * 12.0 / 1e6;
}
BENCHMARK(BM_SessionSeek)->Unit(benchmark::kMillisecond)->Iterations(200);

}  // namespace

BENCHMARK_MAIN();
