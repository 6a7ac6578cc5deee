#pragma once
// Runs one run of a sweep in this process: a fresh simulator from the scenario (restored to the
// sweep's start when it has one), the run's parameter values set at the start through the
// steering path (as `leme-cli run --set` does, so the same bits come out), the sweep's journal,
// then the kept values. A run that fails is a record with its error, never an exception.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "batch/run_record.h"
#include "batch/sweep.h"
#include "hdf5io/h5_table.h"
#include "kernel/calendar.h"
#include "kernel/journal.h"

namespace leme {
class ModelRegistry;
class Simulator;
}  // namespace leme

namespace leme::batch {

// What every run of a sweep fills, found once from the scenario loaded to check the sweep.
struct SweepLayout {
    std::vector<h5::Column> parameterColumns;  // one a parameter, the field's unit and meaning
    std::vector<h5::Column> finalColumns;      // "final:PATH" when PATH is a parameter's too
    std::vector<h5::Column> seriesColumns;     // time first
    std::string scenarioFile;                  // the main file
    std::vector<std::string> scenarioFiles;    // every file it reads
    std::uint64_t hash = 0;                    // of the sweep and of every file the runs read
    Nanoseconds startTime = 0;
};

class RunExecutor {
  public:
    RunExecutor(const Sweep& sweep, const ModelRegistry& registry);
    ~RunExecutor();

    // Loads the scenario, reaches the start and checks the sweep against it: every error is
    // file:line:column naming the statement and the field.
    bool prepare(std::vector<std::string>& errors);
    const SweepLayout& layout() const { return layout_; }
    RunRecord run(std::size_t index) const;

  private:
    std::unique_ptr<Simulator> startedSimulator(std::string& error) const;
    const Sweep& sweep_;
    const ModelRegistry& registry_;
    SweepLayout layout_;
    std::string scenario_;
    std::optional<TaiNanoseconds> epoch_;
    std::uint64_t scenarioHash_ = 0;  // of the scenario's files as prepare() read them
    std::vector<std::byte> start_;    // the start's snapshot; empty to start from the scenario
    std::vector<JournalEntry> journal_;
    std::map<std::string, std::vector<JournalEntry>> journals_;  // vary journal: file -> entries
};

}  // namespace leme::batch
