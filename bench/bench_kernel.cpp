// Kernel overhead: what the scheduler costs per entry point it dispatches, what a link costs per
// copy, what a steering command costs, and what reading a forced output through effective()
// costs. Targets (issue 2): under 50 ns per dispatch, under 10 ns per scalar link copy.
//   build/release/bench/bench_kernel

#include <benchmark/benchmark.h>

#include "kernel/field_link.h"
#include "kernel/simulator.h"

namespace {

using namespace leme;

// The smallest model: one input, one output, an entry point that does almost nothing.
class Tiny : public Model {
  public:
    using Model::Model;
    void publish(Publisher& p) override {
        p.field("U_In", in, {.kind = FieldKind::Input});
        p.field("Y_Out", out, {.kind = FieldKind::Output});
        p.field("Y_Vec", vec, {.kind = FieldKind::Output});
        p.field("U_Vec", vecIn, {.kind = FieldKind::Input});
        p.entryPoint(
            "Step", [this] { out = in + 1.0; }, "out = in + 1");
    }
    double in = 0.0;
    double out = 0.0;
    Eigen::Vector3d vec{1, 2, 3};
    Eigen::Vector3d vecIn{0, 0, 0};
};

// Per entry point: the scheduler pops an event, requeues it, prepares the model's inputs (no
// links here) and calls the entry point. `range(0)` entry points per task.
void BM_EntryPointDispatch(benchmark::State& state) {
    Simulator sim;
    std::vector<EntryPoint*> entries;
    for (int i = 0; i < state.range(0); ++i) {
        auto& m = sim.addModel(std::make_unique<Tiny>("M" + std::to_string(i)));
        entries.push_back(m.entryPoints().front().get());
    }
    sim.configure();
    sim.connect();
    sim.scheduler().schedule(sim.scheduler().addTask("Main", entries), 0, 1, -1);
    sim.initialise();
    Nanoseconds t = 0;
    for (auto _ : state) {
        sim.scheduler().runInstant(t++);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.counters["ns_per_entry_point"] =
        benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EntryPointDispatch)->Arg(1)->Arg(10)->Arg(100);

// The whole run loop in AFAP (commands checked, clock advanced, observers none) per instant.
void BM_RunLoopInstant(benchmark::State& state) {
    Simulator sim;
    auto& m = sim.addModel(std::make_unique<Tiny>("M"));
    sim.configure();
    sim.connect();
    sim.scheduler().schedule(sim.scheduler().addTask("Main", {m.entryPoints().front().get()}), 0,
                             100'000'000, -1);
    sim.initialise();
    constexpr Nanoseconds kBatch = 1000;
    Nanoseconds until = 0;
    for (auto _ : state) {
        until += kBatch * 100'000'000;
        sim.run(until);
    }
    state.counters["ns_per_instant"] =
        benchmark::Counter(static_cast<double>(state.iterations() * kBatch),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RunLoopInstant);

template <bool kVector>
void BM_LinkCopy(benchmark::State& state) {
    Simulator sim;
    auto& a = static_cast<Tiny&>(sim.addModel(std::make_unique<Tiny>("A")));
    sim.addModel(std::make_unique<Tiny>("B"));
    sim.configure();
    const FieldLink link = kVector ? FieldLink{sim.findField("A.Y_Vec"), sim.findField("B.U_Vec")}
                                   : FieldLink{sim.findField("A.Y_Out"), sim.findField("B.U_In")};
    for (auto _ : state) {
        link.transfer();
        benchmark::DoNotOptimize(a.out);
        benchmark::ClobberMemory();
    }
    state.counters["ns_per_copy"] =
        benchmark::Counter(static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_TEMPLATE(BM_LinkCopy, false)->Name("BM_LinkCopyScalar");
BENCHMARK_TEMPLATE(BM_LinkCopy, true)->Name("BM_LinkCopyVector3");

// A link into a forced input: the per-element path.
void BM_LinkCopyForcedDestination(benchmark::State& state) {
    Simulator sim;
    sim.addModel(std::make_unique<Tiny>("A"));
    sim.addModel(std::make_unique<Tiny>("B"));
    sim.configure();
    Field* destination = sim.findField("B.U_Vec");
    destination->force(*parseLiteral("5"), 1);
    const FieldLink link{sim.findField("A.Y_Vec"), destination};
    for (auto _ : state) {
        link.transfer();
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_LinkCopyForcedDestination);

// One steering command applied between instants: resolved once (field, element, bytes), applied,
// journaled. The journal grows, as it does in a session.
void BM_SteeringSet(benchmark::State& state) {
    Simulator sim;
    sim.addModel(std::make_unique<Tiny>("A"));
    sim.configure();
    sim.connect();
    sim.initialise();
    const SteeringCommand command{SteeringAction::Set, "A.U_Vec", *parseLiteral("[1,2,3]")};
    for (auto _ : state) {
        benchmark::DoNotOptimize(sim.execute(command));
    }
}
BENCHMARK(BM_SteeringSet);

// Where a model derives an output from its own output: the effective() read it pays when one of
// its outputs is forced (unforced, it is one comparison).
class Deriving : public Model {
  public:
    using Model::Model;
    void publish(Publisher& p) override {
        p.field("Y_Position", position, {.kind = FieldKind::Output});
        p.field("Y_Distance", distance, {.kind = FieldKind::Output});
        p.dependsOn("Y_Distance", {"Y_Position"});
        p.entryPoint("Step", [this] { distance = effective(position).norm(); }, "distance");
    }
    Eigen::Vector3d position{1, 2, 3};
    double distance = 0.0;
};

void BM_EffectiveRead(benchmark::State& state) {
    Simulator sim;
    auto& m = static_cast<Deriving&>(sim.addModel(std::make_unique<Deriving>("D")));
    sim.configure();
    if (state.range(0) != 0) sim.findField("D.Y_Position")->force(*parseLiteral("[0,3,4]"));
    EntryPoint& step = *sim.findEntryPoint("D.Step");
    for (auto _ : state) {
        step.body();
        benchmark::DoNotOptimize(m.distance);
    }
}
BENCHMARK(BM_EffectiveRead)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
