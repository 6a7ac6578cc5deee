#pragma once
// A batch over MPI ranks (docs/batch.md, "How runs are handed out"). Rank 0 hands out run
// indices on demand, one at a time, so runs of different lengths balance themselves; it stores
// each record as it arrives and, when all are in, writes the results. Rank 0 also runs runs, on
// a thread of its own: only its main thread calls MPI (MPI_THREAD_FUNNELED), polling with
// MPI_Iprobe and sleeping between polls so the dispatcher costs no core. Without mpirun it is
// the same program with one rank.

#include <cstdint>
#include <string>

#include "batch/run_executor.h"
#include "batch/sweep.h"

namespace leme::batch {

struct BatchOptions {
    std::string out;
    bool quiet = false;
};

// Both are called once every rank has prepared `executor` (leme_batch.cpp checks that first).
// Rank 0: the dispatcher and the results; returns the exit code (0 the results are written,
// failed runs included; 2 an error). Other ranks: the worker loop; returns 0.
int dispatchRuns(const Sweep& sweep, const RunExecutor& executor, const BatchOptions& options,
                 int ranks);
int serveRuns(const RunExecutor& executor, std::uint64_t sweepHash);

}  // namespace leme::batch
