// leme-batch: the runs of a sweep file (docs/batch.md), on MPI ranks or in one process.
//   mpirun -np N leme-batch SWEEP --out DIR [--quiet]   # DIR/results.h5, DIR/summary.csv
//   leme-batch SWEEP --out DIR                          # the same, one process
//   leme-batch SWEEP --run K                            # run K alone: its values on stdout
//   leme-batch SWEEP --list                             # the runs' parameter values, not run
// Exit 0 when the results are written (failed runs are in them, and on stderr), 2 on an error;
// --run K exits 1 when run K fails.

#include <mpi.h>

#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "batch/mpi_batch.h"
#include "batch/run_executor.h"
#include "batch/sweep.h"
#include "kernel/literal.h"
#include "kernel/model_registry.h"
#include "models/register_models.h"

namespace {

using namespace leme;
using namespace leme::batch;

const char* kUsage =
    "usage:\n"
    "  mpirun -np N leme-batch SWEEP --out DIR [--quiet]   # or without mpirun: one process\n"
    "  leme-batch SWEEP --run K      # run K (0-based) alone; prints its parameters and values\n"
    "  leme-batch SWEEP --list       # the runs' parameter values, without running them\n"
    "The sweep file's format: docs/batch.md.\n";

int usageError(const std::string& message) {
    std::cerr << "leme-batch: " << message << "\n" << kUsage;
    return 2;
}

void printParameters(const std::vector<ParameterValue>& values) {
    for (const ParameterValue& p : values) std::cout << p.path << " = " << p.text << '\n';
}

int runOne(const RunExecutor& executor, std::size_t index) {
    const RunRecord r = executor.run(index);
    std::cout << "run " << index << ": " << (r.ok ? "ok" : "failed") << '\n';
    printParameters(r.parameters);
    for (std::size_t i = 0; i < r.finals.size(); ++i) {
        std::cout << executor.layout().finalColumns[i].name << " = " << formatDouble(r.finals[i])
                  << '\n';
    }
    if (!r.ok) std::cerr << "leme-batch: run " << index << " failed: " << r.error << '\n';
    return r.ok ? 0 : 1;
}

int listRuns(const Sweep& sweep) {
    for (std::size_t k = 0; k < sweep.runCount(); ++k) {
        std::cout << "run " << k << '\n';
        printParameters(runParameters(sweep, k));
    }
    return 0;
}

// Every rank checks the sweep against the scenario. The same files give the same answer, but a
// node may see others (a stale copy, a missing mount): the ranks compare their answers and the
// hash of what they read before any run is handed out, so a rank that cannot run, or would run
// another sweep, never turns that into "failed" records, which a resume would keep. Rank 0 says
// what is wrong; another rank only where it differs from rank 0.
bool preparedOnEveryRank(RunExecutor& executor, bool parsed, const std::string& sweepFile,
                         std::vector<std::string>& errors, int rank, int ranks) {
    std::uint64_t mine[2] = {0, 0};  // prepared, hash
    try {
        mine[0] = parsed && executor.prepare(errors) ? 1 : 0;
    } catch (const std::exception& e) {
        errors.push_back(sweepFile + ": error: " + e.what());
    }
    mine[1] = executor.layout().hash;
    std::vector<std::uint64_t> all(2 * static_cast<std::size_t>(ranks));
    MPI_Allgather(mine, 2, MPI_UINT64_T, all.data(), 2, MPI_UINT64_T, MPI_COMM_WORLD);
    const bool preparedOnRank0 = all[0] != 0;
    const std::string prefix = "leme-batch: rank " + std::to_string(rank) + ": ";
    if (rank == 0) {
        for (const auto& e : errors) std::cerr << e << '\n';
    } else if (preparedOnRank0 && !mine[0]) {
        for (const auto& e : errors) std::cerr << prefix << e << '\n';
    } else if (preparedOnRank0 && mine[1] != all[1]) {
        std::cerr << prefix << "reads other sweep, scenario, journal or start files than rank 0\n";
    }
    bool everywhere = true;
    for (std::size_t r = 0; r < static_cast<std::size_t>(ranks); ++r) {
        everywhere = everywhere && all[2 * r] != 0 && all[2 * r + 1] == all[1];
    }
    if (!everywhere && rank == 0) {
        std::cerr << (preparedOnRank0 ? "leme-batch: the sweep cannot be run on every rank "
                                        "(their errors above); nothing is run\n"
                                      : "leme-batch: the sweep has errors; nothing is run\n");
    }
    return everywhere;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        std::cout << kUsage;
        return args.empty() ? 2 : 0;
    }
    BatchOptions options;
    std::optional<std::size_t> runIndex;
    bool list = false;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& flag = args[i];
        if (flag == "--quiet") {
            options.quiet = true;
        } else if (flag == "--list") {
            list = true;
        } else if ((flag == "--out" || flag == "--run") && i + 1 < args.size()) {
            const std::string& value = args[++i];
            if (flag == "--out") {
                options.out = value;
                continue;
            }
            std::size_t k = 0;
            const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), k);
            if (ec != std::errc() || end != value.data() + value.size()) {
                return usageError("--run " + value + ": expected a run index (0, 1, ...)");
            }
            runIndex = k;
        } else {
            return usageError(flag == "--out" || flag == "--run" ? flag + " needs a value"
                                                                 : "unknown option " + flag);
        }
    }
    const int modes = int{!options.out.empty()} + int{runIndex.has_value()} + int{list};
    if (modes != 1) return usageError("give one of --out DIR, --run K or --list");

    Sweep sweep;
    std::vector<std::string> errors;
    const bool parsed = parseSweepFile(args[0], sweep, errors);
    if (list || runIndex) {
        // One process, no MPI.
        for (const auto& e : errors) std::cerr << e << '\n';
        if (!parsed) return 2;
        if (list) return listRuns(sweep);
        if (*runIndex >= sweep.runCount()) {
            std::cerr << "leme-batch: --run " << *runIndex << ": the sweep has " << sweep.runCount()
                      << " runs (0 to " << sweep.runCount() - 1 << ")\n";
            return 2;
        }
        ModelRegistry registry;
        models::registerAllModels(registry);
        RunExecutor executor(sweep, registry);
        if (!executor.prepare(errors)) {
            for (const auto& e : errors) std::cerr << e << '\n';
            return 2;
        }
        return runOne(executor, *runIndex);
    }

    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    if (provided < MPI_THREAD_FUNNELED) {
        if (rank == 0) std::cerr << "leme-batch: this MPI offers no MPI_THREAD_FUNNELED\n";
        MPI_Finalize();
        return 2;
    }
    ModelRegistry registry;
    models::registerAllModels(registry);
    RunExecutor executor(sweep, registry);
    int code = 0;
    try {
        if (!preparedOnEveryRank(executor, parsed, args[0], errors, rank, ranks)) {
            code = rank == 0 ? 2 : 0;
        } else {
            code = rank == 0 ? dispatchRuns(sweep, executor, options, ranks)
                             : serveRuns(executor, executor.layout().hash);
        }
    } catch (const std::exception& e) {
        std::cerr << "leme-batch: rank " << rank << ": " << e.what() << '\n';
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    // A rank that is done waits for the others asleep: MPI_Finalize's own wait spins a core,
    // which rank 0's last run would then share.
    MPI_Request everyoneDone;
    MPI_Ibarrier(MPI_COMM_WORLD, &everyoneDone);
    for (int done = 0; MPI_Test(&everyoneDone, &done, MPI_STATUS_IGNORE), !done;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    MPI_Finalize();
    return code;
}
