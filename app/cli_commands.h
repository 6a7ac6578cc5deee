#pragma once
// The leme-cli commands. Each returns the process exit code: 0 success, 2 any error, 3 a run
// held by a breakpoint (--break) before --until.

#include <memory>
#include <optional>
#include <string>

#include "app/cli_options.h"

namespace leme {
class ModelRegistry;
class Simulator;
class SessionRecorder;
}  // namespace leme

namespace leme::cli {

inline constexpr int kExitError = 2;
inline constexpr int kExitBreak = 3;
int fail(const std::string& message);

std::unique_ptr<Simulator> loadForCli(const std::string& scenario,
                                      std::optional<TaiNanoseconds> epoch,
                                      const ModelRegistry& registry);
// Reads, checks and schedules a journal file; entries must come after `after` when given.
bool scheduleJournalFile(Simulator& sim, const std::string& path, std::optional<Nanoseconds> after);
// Checks the run's --fields, --print-final and --break against the simulator, with a message.
bool checkRunOptions(const Simulator& sim, const Options& options);
// Runs to --until with CSV recording, snapshots, breakpoints, final values and the summary.
int driveRun(Simulator& sim, const Options& options, SessionRecorder* recorder);
// FILE.h5 or FILE.hdf5: --record and export write HDF5 (hdf5io/h5_recorder.h).
bool isHdf5File(const std::string& path);

int commandValidate(const Options& options, const ModelRegistry& registry);
int commandFields(const Options& options, const ModelRegistry& registry);
int commandDeps(const Options& options, const ModelRegistry& registry);
int commandDescribe(const Options& options, const ModelRegistry& registry);
int commandRun(const Options& options, const ModelRegistry& registry);
int commandTree(const Options& options);
int commandBranch(const Options& options, const ModelRegistry& registry);
int commandExport(const Options& options, const ModelRegistry& registry);
int commandModels(const ModelRegistry& registry);

}  // namespace leme::cli
