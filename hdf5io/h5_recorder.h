#pragma once
// A recording in HDF5, the counterpart of CsvRecorder: `leme-cli run --record FILE.h5` and
// `leme-cli export ... --h5 FILE`. One table "/records" with the CSV's columns ("time" in s,
// then the fields' elements), units and descriptions as attributes, and the file's origin
// (the command, the scenario) as attributes of the file (docs/batch.md, "HDF5 layout").

#include <string>
#include <vector>

#include "hdf5io/h5_table.h"
#include "kernel/field.h"
#include "kernel/sim_time.h"

namespace leme::h5 {

class Recorder {
  public:
    // every = 0: one row per instant (as CsvRecorder).
    Recorder(std::vector<const Field*> fields, Nanoseconds every);

    // `createdBy` and `scenario` become attributes of the file.
    Result open(const std::string& path, const std::string& createdBy, const std::string& scenario);
    void record(Nanoseconds time);  // a row if one is due at this time
    // A row from recorded bytes: each field's elements, laid out as in its memory.
    void record(Nanoseconds time, const std::vector<const std::byte*>& values);
    Result close();

  private:
    std::vector<const Field*> fields_;
    Nanoseconds every_;
    Nanoseconds nextDue_ = 0;
    bool first_ = true;
    File file_;
    Table table_;
    std::vector<double> numbers_;
    std::vector<std::string> texts_;
};

}  // namespace leme::h5
