#include "hdf5io/h5_table.h"

#include <hdf5.h>

#include <cstring>

namespace leme::h5 {

namespace {
// Rows per chunk: large enough that appending is cheap, small enough that a short table stays
// small on disk.
constexpr std::size_t kChunkRows = 256;
}  // namespace

Table::~Table() { finish(); }

Result Table::create(File& file, const std::string& datasetPath, std::vector<Column> columns) {
    columns_ = std::move(columns);
    path_ = file.path() + ":" + datasetPath;
    offsets_.clear();
    rowSize_ = 0;
    numberCount_ = textCount_ = 0;
    for (const Column& c : columns_) {
        offsets_.push_back(rowSize_);
        rowSize_ += c.text ? sizeof(char*) : sizeof(double);
        (c.text ? textCount_ : numberCount_)++;
    }
    if (columns_.empty()) return Result::failure(path_ + ": a table needs a column");
    type_ = H5Tcreate(H5T_COMPOUND, rowSize_);
    const hid_t text = H5Tcopy(H5T_C_S1);
    H5Tset_size(text, H5T_VARIABLE);
    H5Tset_cset(text, H5T_CSET_UTF8);
    for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (H5Tinsert(type_, columns_[i].name.c_str(), offsets_[i],
                      columns_[i].text ? text : H5T_NATIVE_DOUBLE) < 0) {
            H5Tclose(text);
            return Result::failure(path_ + ": cannot make column " + columns_[i].name +
                                   " (a name used twice?)");
        }
    }
    H5Tclose(text);
    const hsize_t initial = 0;
    const hsize_t unlimited = H5S_UNLIMITED;
    const hid_t space = H5Screate_simple(1, &initial, &unlimited);
    const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
    const hsize_t chunk = kChunkRows;
    H5Pset_chunk(properties, 1, &chunk);
    // Links in the path ("/series/run_000001") are made as needed.
    const hid_t links = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(links, 1);
    dataset_ =
        H5Dcreate2(file.id(), datasetPath.c_str(), type_, space, links, properties, H5P_DEFAULT);
    H5Pclose(links);
    H5Pclose(properties);
    H5Sclose(space);
    if (dataset_ < 0) return Result::failure(path_ + ": cannot create the dataset");
    std::vector<std::string> names, units, descriptions;
    for (const Column& c : columns_) {
        names.push_back(c.name);
        units.push_back(c.unit);
        descriptions.push_back(c.description);
    }
    for (const auto& [name, values] :
         {std::pair{"columns", &names}, {"units", &units}, {"descriptions", &descriptions}}) {
        if (Result r = file.setAttribute(datasetPath, name, *values); !r) return r;
    }
    return Result::success();
}

void Table::append(const std::vector<double>& numbers, const std::vector<std::string>& texts) {
    if (dataset_ < 0 || !error_) return;
    if (numbers.size() != numberCount_ || texts.size() != textCount_) {
        error_ = Result::failure(path_ + ": a row of the wrong width");
        return;
    }
    // Numbers go into place now; the text pointers are set at flush, when strings_ stops moving.
    buffer_.resize((buffered_ + 1) * rowSize_);
    std::byte* row = buffer_.data() + buffered_ * rowSize_;
    std::size_t n = 0;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (!columns_[i].text) std::memcpy(row + offsets_[i], &numbers[n++], sizeof(double));
    }
    strings_.insert(strings_.end(), texts.begin(), texts.end());
    if (++buffered_ == kChunkRows) flush();
}

void Table::flush() {
    if (buffered_ == 0 || !error_) return;
    for (std::size_t r = 0; r < buffered_; ++r) {
        std::size_t t = 0;
        for (std::size_t i = 0; i < columns_.size(); ++i) {
            if (!columns_[i].text) continue;
            const char* text = strings_[r * textCount_ + t++].c_str();
            std::memcpy(buffer_.data() + r * rowSize_ + offsets_[i], &text, sizeof text);
        }
    }
    const hsize_t start = written_;
    const hsize_t count = buffered_;
    const hsize_t size = written_ + buffered_;
    bool ok = H5Dset_extent(dataset_, &size) >= 0;
    const hid_t fileSpace = H5Dget_space(dataset_);
    const hid_t memorySpace = H5Screate_simple(1, &count, nullptr);
    ok =
        ok && H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, &start, nullptr, &count, nullptr) >= 0;
    ok = ok && H5Dwrite(dataset_, type_, memorySpace, fileSpace, H5P_DEFAULT, buffer_.data()) >= 0;
    H5Sclose(memorySpace);
    H5Sclose(fileSpace);
    if (!ok) error_ = Result::failure(path_ + ": write failed");
    written_ += buffered_;
    buffered_ = 0;
    buffer_.clear();
    strings_.clear();
}

Result Table::finish() {
    if (dataset_ >= 0) {
        flush();
        if (H5Dclose(dataset_) < 0 && error_) error_ = Result::failure(path_ + ": write failed");
    }
    // The type is made before the dataset: a create() that failed half-way leaves it open.
    if (type_ >= 0) H5Tclose(type_);
    dataset_ = type_ = -1;
    return error_;
}

}  // namespace leme::h5
