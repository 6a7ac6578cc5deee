#include "kernel/csv_recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstring>

#include "kernel/field_string.h"

namespace leme {

namespace {
// Rows are written when this much is kept, or a second after the last write.
constexpr std::size_t kWriteBytes = 64 * 1024;
constexpr auto kWriteInterval = std::chrono::seconds(1);

// RFC 4180 quoting, so a string with a comma stays one column.
std::string csvText(std::string_view text) {
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}
}  // namespace

CsvRecorder::CsvRecorder(std::vector<const Field*> fields, Nanoseconds every)
    : fields_(std::move(fields)), every_(every) {}

CsvRecorder::~CsvRecorder() { finish(); }

bool CsvRecorder::open(const std::string& path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) return false;
    pending_ = header(fields_) + '\n';
    write();
    return !failed_;
}

void CsvRecorder::write() {
    std::size_t written = 0;
    while (written < pending_.size() && !failed_) {
        const ssize_t n = ::write(fd_, pending_.data() + written, pending_.size() - written);
        if (n <= 0) failed_ = true;
        written += n > 0 ? static_cast<std::size_t>(n) : 0;
    }
    pending_.clear();
    lastWrite_ = std::chrono::steady_clock::now();
}

bool CsvRecorder::finish() {
    if (fd_ < 0) return !failed_;
    write();
    if (::fsync(fd_) != 0 || ::close(fd_) != 0) failed_ = true;
    fd_ = -1;
    return !failed_;
}

std::string CsvRecorder::header(const std::vector<const Field*>& fields) {
    std::string text = "time";
    for (const Field* f : fields) {
        if (f->count() == 1) {
            text += "," + f->path();
        } else {
            for (std::size_t i = 0; i < f->count(); ++i) {
                text += "," + f->path() + "[" + std::to_string(i) + "]";
            }
        }
    }
    return text;
}

std::string CsvRecorder::row(Nanoseconds time, const std::vector<const Field*>& fields) {
    std::string text = formatSeconds(time);
    for (const Field* f : fields) {
        for (std::size_t i = 0; i < f->count(); ++i) {
            text += ",";
            // Booleans as 0/1 so every column plots as a number.
            if (f->elementKind() == ElementKind::Text) {
                FieldString v;
                std::memcpy(&v, f->effectiveElement(i), sizeof v);
                text += csvText(v.view());
                continue;
            }
            // Enumerations as their numbers too (docs/journal.md says so; the names are in
            // leme-cli describe).
            if (f->type() == FieldType::Enum) {
                text += std::to_string(static_cast<long long>(f->elementAsDouble(i)));
                continue;
            }
            text += f->elementKind() == ElementKind::Bool ? (f->elementAsDouble(i) != 0 ? "1" : "0")
                                                          : f->elementText(i);
        }
    }
    return text;
}

std::string CsvRecorder::row(Nanoseconds time, const std::vector<const Field*>& fields,
                             const std::vector<const std::byte*>& values) {
    std::string text = formatSeconds(time);
    for (std::size_t k = 0; k < fields.size(); ++k) {
        const Field* f = fields[k];
        const std::size_t size = elementSize(f->elementKind());
        for (std::size_t i = 0; i < f->count(); ++i) {
            const std::byte* p = values[k] + i * size;
            text += ",";
            switch (f->elementKind()) {
                case ElementKind::Bool: {
                    bool b;
                    std::memcpy(&b, p, sizeof b);
                    text += b ? "1" : "0";
                    break;
                }
                case ElementKind::Int32: {
                    std::int32_t v;
                    std::memcpy(&v, p, sizeof v);
                    text += std::to_string(v);
                    break;
                }
                case ElementKind::Int64: {
                    std::int64_t v;
                    std::memcpy(&v, p, sizeof v);
                    text += std::to_string(v);
                    break;
                }
                case ElementKind::Double: {
                    double v;
                    std::memcpy(&v, p, sizeof v);
                    text += formatDouble(v);
                    break;
                }
                case ElementKind::Text: {
                    FieldString v;
                    std::memcpy(&v, p, sizeof v);
                    text += csvText(v.view());
                    break;
                }
            }
        }
    }
    return text;
}

void CsvRecorder::record(Nanoseconds time) {
    if (every_ > 0) {
        if (!first_ && time < nextDue_) return;
        nextDue_ = (time / every_ + 1) * every_;
    }
    first_ = false;
    pending_ += row(time, fields_);
    pending_ += '\n';
    if (pending_.size() >= kWriteBytes ||
        std::chrono::steady_clock::now() - lastWrite_ >= kWriteInterval) {
        write();
    }
}

}  // namespace leme
