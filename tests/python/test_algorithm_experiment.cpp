// Thesis scenario 8 (6.10, Table 6.8) in scenarios/algorithm-experiment: the worst Sun
// determination errors of the least squares under elevation masks and albedo, and of the MLP
// inside and outside its training region; and the two MLPs (Eigen, numpy) and the two least
// squares (C, numpy) agreeing on every cycle.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "kernel/journal_check.h"
#include "tests/python/script_rig.h"

namespace leme::testing {
namespace {

const std::string kFolder = LEME_SOURCE_DIR "/scenarios/algorithm-experiment";

std::unique_ptr<Simulator> loadExperiment(const std::string& journal) {
    LoadedScenario loaded = loadScenario(kFolder, allModels());
    EXPECT_TRUE(loaded.errors.empty()) << loaded.errors.front();
    if (!loaded.simulator) return nullptr;
    std::vector<JournalEntry> entries;
    const auto errors =
        checkJournalFile(*loaded.simulator, kFolder + "/" + journal, std::nullopt, entries);
    EXPECT_TRUE(errors.empty()) << errors.front();
    loaded.simulator->scheduleJournal(entries, journal);
    return std::move(loaded.simulator);
}

struct Experiment {
    double maskDeg = 0.0;
    bool albedo = false;
    double worstDeg = 0.0;
};

// Runs the journal's experiments (each starts with `trigger Worst.Reset`) and reads the worst
// error of each just before the next starts.
std::vector<Experiment> runExperiments(const std::string& journal, const std::string& maskField) {
    auto sim = loadExperiment(journal);
    std::vector<JournalEntry> entries;
    checkJournalFile(*sim, kFolder + "/" + journal, std::nullopt, entries);
    std::vector<Experiment> experiments;
    std::vector<Nanoseconds> starts;
    Experiment next;  // the mask and albedo set just before a reset are that experiment's
    for (const JournalEntry& e : entries) {
        if (e.command.target == maskField) {
            next.maskDeg = std::stod(e.command.value.items[0]) * 180.0 / std::numbers::pi;
        }
        if (e.command.target == "Albedo_J2BF.FrameRot_Y_Vector_B") {
            next.albedo = e.command.value.items[2] != "0.0";
        }
        if (e.command.target == "Worst.Reset") {
            starts.push_back(e.time);
            experiments.push_back(next);
        }
    }
    starts.push_back(entries.back().time + 1'000'000'000);
    for (std::size_t i = 0; i < experiments.size(); ++i) {
        EXPECT_TRUE(sim->run(starts[i + 1] - 1));
        experiments[i].worstDeg = sim->findField("Worst.Worst_Y_MaxErrorDeg")->elementAsDouble(0);
        std::printf("%s: mask %2.0f deg, %-9s worst error %7.3f deg\n", journal.c_str(),
                    experiments[i].maskDeg, experiments[i].albedo ? "albedo" : "no albedo",
                    experiments[i].worstDeg);
    }
    return experiments;
}

// Table 6.8, least squares: without albedo 0.02 deg with no mask, growing with the mask (18 deg
// at 20, 36.88 at 30); albedo raises the unmasked error (14.92 deg) and lowers the masked one at
// 20 deg (11). The thesis's Sun directions and albedo vectors are not given, so the pattern is
// asserted, not the numbers (here 0.000, 21.7, 32.2 without albedo; 31.7, 18.5, 32.2 with).
TEST(AlgorithmExperiment, LeastSquaresReproducesTable68Pattern) {
    const auto runs = runExperiments("least-squares.journal", "SunDet.SunDet_P_MinElevation");
    ASSERT_EQ(runs.size(), 6u);
    std::map<std::pair<int, bool>, double> worst;
    for (const Experiment& e : runs) {
        worst[std::make_pair(static_cast<int>(std::lround(e.maskDeg)), e.albedo)] = e.worstDeg;
    }
    auto at = [&](int mask, bool albedo) { return worst[std::make_pair(mask, albedo)]; };
    EXPECT_LT(at(0, false), 0.1);
    EXPECT_GT(at(20, false), at(0, false) + 1.0);
    EXPECT_GT(at(30, false), at(20, false));
    EXPECT_GT(at(0, true), at(0, false) + 1.0);
    // "with an elevation mask of 20 deg, the presence of albedo has decreased the error, since its
    // contribution to the CSS currents has cancelled the effect of the elevation filter".
    EXPECT_LT(at(20, true), at(20, false));
}

// Table 6.8's MLP: "a determination error around 4 degrees without albedo and 32.06 degrees with
// albedo, but only in favorable geometry conditions"; where it was not trained, "almost 89".
TEST(AlgorithmExperiment, MlpIsCloseInsideItsTrainingRegionAndFarOffOutside) {
    const auto runs = runExperiments("mlp.journal", "");
    ASSERT_EQ(runs.size(), 3u);
    const double inside = runs[0].worstDeg;
    const double insideAlbedo = runs[1].worstDeg;
    const double sphere = runs[2].worstDeg;
    EXPECT_LT(inside, 5.0);
    EXPECT_GT(insideAlbedo, inside);
    EXPECT_GT(sphere, 30.0);
}

// The native and the Python implementations of each algorithm, on every cycle of the sweeps.
double worstDifference(const std::string& journal, const std::string& a, const std::string& b,
                       int& cycles) {
    auto sim = loadExperiment(journal);
    const Field* fa = sim->findField(a);
    const Field* fb = sim->findField(b);
    double worst = 0.0;
    cycles = 0;
    sim->addInstantObserver([&](Nanoseconds t) {
        if (t < 30'000'000'000) return;  // from the sweep's start
        ++cycles;
        for (std::size_t i = 0; i < 3; ++i) {
            worst = std::max(worst, std::abs(fa->elementAsDouble(i) - fb->elementAsDouble(i)));
        }
    });
    EXPECT_TRUE(sim->run(sim->simulationTime() + 200'000'000'000));
    return worst;
}

TEST(AlgorithmExperiment, NativeAndPythonMlpAgreeTo1e9) {
    int cycles = 0;
    EXPECT_LT(worstDifference("mlp.journal", "MLP.SunMLP_Y_SunVector_B",
                              "PyMLP.PyMLP_Y_SunVector_B", cycles),
              1e-9);
    EXPECT_GT(cycles, 600);
}

TEST(AlgorithmExperiment, NativeAndPythonLeastSquaresAgreeTo1e9) {
    int cycles = 0;
    EXPECT_LT(worstDifference("least-squares.journal", "SunDet.SunDet_Y_SunVector_B",
                              "PySunDet.PySun_Y_SunVector_B", cycles),
              1e-9);
    EXPECT_GT(cycles, 1200);
}

}  // namespace
}  // namespace leme::testing
