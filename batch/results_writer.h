#pragma once
// The results of a batch, written by rank 0 once every run is stored (docs/batch.md, "HDF5
// layout"): DIR/results.h5 with the table /runs (one row a run: its index, status, parameter
// values, final values, wall time and error) and the kept time series /series/run_NNNNNN, the
// sweep's and the scenario's text as attributes; and DIR/summary.csv with the table's columns.
// Both are written to a temporary name and renamed, so a reader never sees half a file.

#include <functional>
#include <string>
#include <vector>

#include "batch/run_executor.h"
#include "batch/run_record.h"

namespace leme::batch {

// Gives run `index`'s kept time series (rows: time, then the series columns).
using SeriesSource =
    std::function<Result(std::size_t index, std::vector<std::vector<double>>& rows)>;

// `records`: every run of the sweep, in index order (their series are not needed: `series`
// reads them one run at a time).
Result writeResults(const std::string& directory, const Sweep& sweep, const SweepLayout& layout,
                    const std::vector<RunRecord>& records, const SeriesSource& series);

}  // namespace leme::batch
