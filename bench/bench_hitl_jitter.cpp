// Real-time jitter of scenarios/hitl at 10 Hz with the OBC in the loop. Usage:
//   bench_hitl_jitter DEVICE [SECONDS]
// with leme-obc (or the firmware in QEMU) on the other end of DEVICE. The run goes in real time;
// each instant's wall time is compared with its due time (start + simulation time). Prints the
// mean, standard deviation, largest lateness and the 99th percentile, in milliseconds, and the
// link's round trip at the end.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "kernel/literal.h"
#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/simulator.h"
#include "kernel/time_keeper.h"
#include "models/register_models.h"

int main(int argc, char** argv) {
    using namespace leme;
    using Clock = std::chrono::steady_clock;
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_hitl_jitter DEVICE [SECONDS]\n");
        return 2;
    }
    const double seconds = argc > 2 ? std::stod(argv[2]) : 30.0;
    ModelRegistry registry;
    models::registerAllModels(registry);
    LoadedScenario loaded = loadScenario(LEME_SOURCE_DIR "/scenarios/hitl", registry);
    if (!loaded.simulator) {
        std::fprintf(stderr, "%s\n", loaded.errors.front().c_str());
        return 2;
    }
    Simulator& sim = *loaded.simulator;
    Result set = sim.execute(
        {SteeringAction::Set, "ObcIF.ObcIF_P_Device", *parseLiteral(quoteString(argv[1]))});
    if (!set) {
        std::fprintf(stderr, "%s\n", set.message.c_str());
        return 2;
    }
    sim.timeKeeper().setSpeed({SpeedMode::RealTime, 1.0});
    std::vector<double> lateness;  // ms
    Clock::time_point start{};
    Nanoseconds first = -1;
    sim.addInstantObserver([&](Nanoseconds t) {
        const auto now = Clock::now();
        if (first < 0) {
            first = t;
            start = now;
            return;
        }
        const auto due = start + std::chrono::nanoseconds(t - first);
        lateness.push_back(std::chrono::duration<double, std::milli>(now - due).count());
    });
    sim.run(secondsToNanoseconds(seconds));
    std::vector<double> sorted = lateness;
    std::sort(sorted.begin(), sorted.end());
    double mean = 0;
    for (double v : lateness) mean += v;
    mean /= static_cast<double>(lateness.size());
    double var = 0;
    for (double v : lateness) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / static_cast<double>(lateness.size()));
    std::printf("instants %zu  lateness ms: mean %.3f  sd %.3f  p99 %.3f  max %.3f\n",
                lateness.size(), mean, sd, sorted[sorted.size() * 99 / 100], sorted.back());
    std::printf("round trip %s s, OBC cycle %s, bad frames %s, link fault %s\n",
                sim.findField("ObcIF.ObcIF_Y_RoundTrip")->valueText().c_str(),
                sim.findField("ObcIF.ObcIF_Y_ObcCycle")->valueText().c_str(),
                sim.findField("ObcIF.ObcIF_Y_BadFrames")->valueText().c_str(),
                sim.findField("ObcIF.ObcIF_Y_LinkFault")->valueText().c_str());
    return 0;
}
