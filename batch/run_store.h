#pragma once
// DIR/runs/: one file a finished run (NNNNNN.run, batch/run_record.h), written as it arrives to
// a temporary name and renamed, so a batch killed at any moment leaves whole records only. A
// batch started again on the same DIR reads them and runs only the missing indices.

#include <cstdint>
#include <string>
#include <vector>

#include "batch/run_record.h"
#include "kernel/result.h"

namespace leme::batch {

class RunStore {
  public:
    RunStore(std::string directory, std::uint64_t sweepHash);

    // Makes DIR/runs and reads what is there. A record of another sweep is an error (results
    // of two sweeps must not mix); a damaged one is reported in `warnings` and run again.
    Result open(std::size_t runCount, std::vector<std::string>& warnings);
    bool has(std::size_t index) const { return have_[index] != 0; }
    std::size_t stored() const { return stored_; }
    Result store(const RunRecord& record);
    // A worker's message: stored only when it is a record of this sweep for run `expected`.
    Result storeEncoded(const std::string& text, std::size_t expected, RunRecord& decoded);
    // Every record, in index order, without their time series (call when all are stored) ...
    Result readAll(std::vector<RunRecord>& records) const;
    // ... and one whole: the series are read one run at a time, so memory stays small.
    Result read(std::size_t index, RunRecord& record) const;

  private:
    std::string fileOf(std::size_t index) const;
    std::string directory_;
    std::uint64_t hash_;
    std::vector<unsigned char> have_;
    std::size_t stored_ = 0;
};

}  // namespace leme::batch
