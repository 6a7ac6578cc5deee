#include "kernel/csv_recorder.h"

#include <cstring>

#include "kernel/field_string.h"

namespace leme {

namespace {
// RFC 4180 quoting, so a string with a comma stays one column.
std::string csvText(std::string_view text) {
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}
}  // namespace

CsvRecorder::CsvRecorder(std::vector<const Field*> fields, Nanoseconds every)
    : fields_(std::move(fields)), every_(every) {}

bool CsvRecorder::open(const std::string& path) {
    out_.open(path, std::ios::trunc);
    if (!out_) return false;
    out_ << header(fields_) << '\n';
    return out_.good();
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
    out_ << row(time, fields_) << '\n';
}

}  // namespace leme
