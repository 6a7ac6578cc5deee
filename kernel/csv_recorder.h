#pragma once
// Writes chosen fields to a CSV file after each instant (or every N seconds): a header "time"
// then one column per scalar, "path[i]" per element of vectors, quaternions (x,y,z,w) and
// arrays; values at full double precision (shortest text that reads back exactly).
//
// Append-only and streamed, so a long run can be read while it goes: rows are kept in memory and
// written whole lines at a time, at least every second of wall time. A run killed at any point
// leaves the header and complete rows; only the last line can be cut short (it then lacks its
// newline, and a reader drops it). Rows of the last second may be lost.

#include <chrono>
#include <string>
#include <vector>

#include "kernel/field.h"
#include "kernel/sim_time.h"

namespace leme {

class CsvRecorder {
  public:
    // every = 0: one row per instant.
    CsvRecorder(std::vector<const Field*> fields, Nanoseconds every);
    ~CsvRecorder();
    CsvRecorder(const CsvRecorder&) = delete;
    CsvRecorder& operator=(const CsvRecorder&) = delete;

    bool open(const std::string& path);
    void record(Nanoseconds time);  // writes a row if one is due at this time
    // Writes the rows kept and closes the file; false if any write failed.
    bool finish();

    static std::string header(const std::vector<const Field*>& fields);
    static std::string row(Nanoseconds time, const std::vector<const Field*>& fields);
    // The same row from recorded bytes: each field's elements, laid out as in its memory.
    static std::string row(Nanoseconds time, const std::vector<const Field*>& fields,
                           const std::vector<const std::byte*>& values);

  private:
    void write();

    std::vector<const Field*> fields_;
    Nanoseconds every_;
    Nanoseconds nextDue_ = 0;
    bool first_ = true;
    int fd_ = -1;
    bool failed_ = false;
    std::string pending_;  // whole lines not yet written
    std::chrono::steady_clock::time_point lastWrite_;
};

}  // namespace leme
