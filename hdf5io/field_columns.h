#pragma once
// The columns a set of fields makes in a table, the same as CsvRecorder's header: one per scalar,
// "path[i]" per element of vectors, quaternions and arrays. Numbers are float64 (booleans 0/1,
// enumerations their numbers, as in the CSV); strings are text columns. Each column carries its
// field's unit and description.

#include <cstddef>
#include <string>
#include <vector>

#include "hdf5io/h5_table.h"
#include "kernel/field.h"
#include "kernel/sim_time.h"

namespace leme::h5 {

std::vector<Column> fieldColumns(const std::vector<const Field*>& fields);

// A time as the double nearest its exact decimal (what the CSV's "0.3" reads back as; ns * 1e-9
// can be one ulp off).
double secondsValue(Nanoseconds time);

// Appends one field's elements to a row: numbers from the value readers see now ...
void appendFieldValues(const Field& field, std::vector<double>& numbers,
                       std::vector<std::string>& texts);
// ... or from recorded bytes, laid out as in the field's memory (session frames).
void appendFieldValues(const Field& field, const std::byte* bytes, std::vector<double>& numbers,
                       std::vector<std::string>& texts);

}  // namespace leme::h5
