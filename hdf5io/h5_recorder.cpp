#include "hdf5io/h5_recorder.h"

#include "hdf5io/field_columns.h"

namespace leme::h5 {

Recorder::Recorder(std::vector<const Field*> fields, Nanoseconds every)
    : fields_(std::move(fields)), every_(every) {}

Result Recorder::open(const std::string& path, const std::string& createdBy,
                      const std::string& scenario) {
    if (Result r = file_.create(path); !r) return r;
    std::vector<Column> columns{{"time", false, "s", "simulation time"}};
    for (Column& c : fieldColumns(fields_)) columns.push_back(std::move(c));
    if (Result r = table_.create(file_, "/records", std::move(columns)); !r) return r;
    if (Result r = file_.setAttribute("/", "created_by", createdBy); !r) return r;
    return file_.setAttribute("/", "scenario", scenario);
}

void Recorder::record(Nanoseconds time) {
    if (every_ > 0) {
        if (!first_ && time < nextDue_) return;
        nextDue_ = (time / every_ + 1) * every_;
    }
    first_ = false;
    numbers_.assign(1, secondsValue(time));
    texts_.clear();
    for (const Field* f : fields_) appendFieldValues(*f, numbers_, texts_);
    table_.append(numbers_, texts_);
}

void Recorder::record(Nanoseconds time, const std::vector<const std::byte*>& values) {
    numbers_.assign(1, secondsValue(time));
    texts_.clear();
    for (std::size_t k = 0; k < fields_.size(); ++k) {
        appendFieldValues(*fields_[k], values[k], numbers_, texts_);
    }
    table_.append(numbers_, texts_);
}

Result Recorder::close() {
    // A table that failed to write is not put in place: ~File drops the temporary.
    if (Result r = table_.finish(); !r) return r;
    return file_.close();
}

}  // namespace leme::h5
