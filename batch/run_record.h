#pragma once
// What one run of a sweep produced, and its text form: the message a worker rank sends to rank
// 0 and the file DIR/runs/K.run that rank 0 stores it in as it arrives (written to a temporary
// file and renamed, so a killed batch leaves whole records only and resumes from them). Doubles
// are written as their shortest round-trip text, so a record reads back to the same bits.
//
//   leme-batch-run 1
//   sweep 5f0c7e2a9d13b64e        the sweep's hash: a record of another sweep is not reused
//   index 17
//   status ok | failed
//   error TEXT                    failed runs: why, on one line
//   wall 0.412                    s
//   parameter PATH TEXT           one a parameter, in the sweep's order
//   final V1 V2 ...               in the layout's final columns
//   row T V1 V2 ...               one a kept time-series row

#include <cstdint>
#include <string>
#include <vector>

#include "batch/sweep.h"

namespace leme::batch {

struct RunRecord {
    std::size_t index = 0;
    bool ok = false;
    std::string error;
    double wallSeconds = 0;
    std::vector<ParameterValue> parameters;
    std::vector<double> finals;
    std::vector<std::vector<double>> series;  // rows: time, then the series columns
};

std::string encodeRunRecord(const RunRecord& record, std::uint64_t sweepHash);
// False with `error` for a damaged record or one of another sweep.
bool decodeRunRecord(const std::string& text, std::uint64_t sweepHash, RunRecord& record,
                     std::string& error);

}  // namespace leme::batch
