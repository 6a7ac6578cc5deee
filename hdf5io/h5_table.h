#pragma once
// An appendable table in an HDF5 file: a one-dimensional, chunked, extendible dataset of a
// compound type, one member per column (a float64 number or a variable-length UTF-8 text), so
// h5py reads it as a structured array (`f["records"]["time"]`) and pandas as a frame. The
// columns' names, units and descriptions are also attributes of the dataset (string arrays in
// column order), because compound members carry no attributes of their own.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hdf5io/h5_file.h"

namespace leme::h5 {

struct Column {
    std::string name;
    bool text = false;  // else a float64 number
    std::string unit;   // "" when none
    std::string description;
};

class Table {
  public:
    Table() = default;
    ~Table();
    Table(const Table&) = delete;
    Table& operator=(const Table&) = delete;

    Result create(File& file, const std::string& datasetPath, std::vector<Column> columns);
    // One row: a value per number column and a text per text column, each in column order.
    // Rows are buffered and written in chunks; a write error is kept for finish().
    void append(const std::vector<double>& numbers, const std::vector<std::string>& texts = {});
    // Writes the buffered rows and closes the dataset.
    Result finish();
    std::uint64_t rows() const { return written_ + buffered_; }
    const std::vector<Column>& columns() const { return columns_; }

  private:
    void flush();
    std::vector<Column> columns_;
    std::vector<std::size_t> offsets_;
    std::size_t rowSize_ = 0;
    std::size_t numberCount_ = 0;
    std::size_t textCount_ = 0;
    std::int64_t dataset_ = -1;
    std::int64_t type_ = -1;
    std::vector<std::byte> buffer_;     // buffered_ rows of rowSize_ bytes
    std::vector<std::string> strings_;  // the texts the buffered rows point to
    std::size_t buffered_ = 0;
    std::uint64_t written_ = 0;
    std::string path_;
    Result error_ = Result::success();
};

}  // namespace leme::h5
