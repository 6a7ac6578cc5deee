#pragma once
// Writes chosen fields to a CSV file after each instant (or every N seconds): a header "time"
// then one column per scalar, "path[i]" per element of vectors, quaternions (x,y,z,w) and
// arrays; values at full double precision (shortest text that reads back exactly).

#include <fstream>
#include <string>
#include <vector>

#include "kernel/field.h"
#include "kernel/sim_time.h"

namespace leme {

class CsvRecorder {
  public:
    // every = 0: one row per instant.
    CsvRecorder(std::vector<const Field*> fields, Nanoseconds every);

    bool open(const std::string& path);
    void record(Nanoseconds time);  // writes a row if one is due at this time
    bool good() const { return out_.good(); }

    static std::string header(const std::vector<const Field*>& fields);
    static std::string row(Nanoseconds time, const std::vector<const Field*>& fields);
    // The same row from recorded bytes: each field's elements, laid out as in its memory.
    static std::string row(Nanoseconds time, const std::vector<const Field*>& fields,
                           const std::vector<const std::byte*>& values);

  private:
    std::vector<const Field*> fields_;
    Nanoseconds every_;
    Nanoseconds nextDue_ = 0;
    bool first_ = true;
    std::ofstream out_;
};

}  // namespace leme
