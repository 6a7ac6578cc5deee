// Thesis scenario 11 (section 6.13) in scenarios/performance: its interventions replayed from
// thesis.journal move AlbedoMain and AlbedoSC between threads and slow AlbedoSC down. The thesis's
// threads made results depend on timing (its footnote 12); Leme's must not: with 1, 2 or 3
// threads, the journal's assignments and random ones, the state is the bits of the run on one
// thread with every task on it (docs/design.md, "Threads").

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "kernel/journal.h"
#include "kernel/scenario_loader.h"
#include "kernel/simulator.h"
#include "tests/test_support.h"

namespace leme {
namespace {

std::vector<JournalEntry> thesisJournal(bool withAssignments) {
    const std::string file = LEME_SOURCE_DIR "/scenarios/performance/thesis.journal";
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::vector<JournalEntry> entries;
    std::string error;
    EXPECT_TRUE(parseJournal(text.str(), file, entries, error)) << error;
    if (!withAssignments) {
        std::erase_if(entries, [](const JournalEntry& e) {
            return e.command.action == SteeringAction::Assign;
        });
    }
    return entries;
}

std::unique_ptr<Simulator> load(std::size_t threads) {
    ScenarioOptions options;
    options.threads = threads;
    LoadedScenario loaded =
        loadScenario(LEME_SOURCE_DIR "/scenarios/performance", testing::allModels(), options);
    EXPECT_TRUE(loaded.errors.empty()) << (loaded.errors.empty() ? "" : loaded.errors.front());
    return std::move(loaded.simulator);
}

// Every field's bytes but the Scheduler's (wall-clock times, and where tasks run).
std::string state(const Simulator& sim) {
    std::string bytes = formatSeconds(sim.simulationTime());
    for (const Field* f : sim.fields()) {
        if (f->path().starts_with("Scheduler.")) continue;
        bytes.append(reinterpret_cast<const char*>(f->effectiveData()), f->byteSize());
    }
    return bytes;
}

constexpr Nanoseconds kHalfway = 60'000'000'000;
constexpr Nanoseconds kEnd = 120'000'000'000;  // after the last intervention, at 118.5 s

}  // namespace

TEST(PerformanceScenario, ThreadsAndAssignmentsNeverChangeABit) {
    auto reference = load(1);
    ASSERT_TRUE(reference);
    reference->scheduleJournal(thesisJournal(false));
    ASSERT_TRUE(reference->run(kHalfway));
    const std::string halfway = state(*reference);
    ASSERT_TRUE(reference->run(kEnd));
    const std::string end = state(*reference);
    EXPECT_EQ(reference->scheduler().threadCount(), 1u);
    // The scenario is what it says: the fine grid, and AlbedoSC slowed to 0.5 Hz at 105.4 s.
    EXPECT_EQ(reference->findField("Albedo.Albedo_Y_CellCount")->elementAsDouble(0), 518400.0);
    EXPECT_GT(reference->findField("Albedo.Albedo_Y_SeenCells")->elementAsDouble(0), 0.0);

    for (std::size_t threads : {1u, 2u, 3u}) {
        auto sim = load(threads);
        ASSERT_TRUE(sim);
        sim->scheduleJournal(thesisJournal(true), "thesis.journal");
        ASSERT_TRUE(sim->run(kHalfway));
        EXPECT_EQ(state(*sim), halfway) << threads << " threads";
        ASSERT_TRUE(sim->run(kEnd));
        EXPECT_EQ(state(*sim), end) << threads << " threads";
        // The journal made threads 1 and 2 (AlbedoMain to 1, AlbedoSC to 2).
        EXPECT_EQ(sim->scheduler().threadCount(), std::max<std::size_t>(threads, 3));
        EXPECT_EQ(sim->scheduler().findTask("AlbedoSC")->thread, 2u);
    }

    // Any task on any of three threads, reassigned every 10 s.
    auto sim = load(3);
    ASSERT_TRUE(sim);
    sim->scheduleJournal(thesisJournal(false));
    std::mt19937 random(11);
    for (Nanoseconds t = 0; t < kEnd; t += 10'000'000'000) {
        for (const auto& task : sim->scheduler().tasks()) {
            SteeringCommand assign{SteeringAction::Assign, task->name, {}};
            assign.thread = random() % 3;
            ASSERT_TRUE(sim->execute(assign));
        }
        ASSERT_TRUE(sim->run(t + 10'000'000'000 - 1));
    }
    ASSERT_TRUE(sim->run(kEnd));
    EXPECT_EQ(state(*sim), end);
}

}  // namespace leme
