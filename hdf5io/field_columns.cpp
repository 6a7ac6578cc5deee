#include "hdf5io/field_columns.h"

#include <charconv>
#include <cstdint>
#include <cstring>

#include "kernel/field_string.h"

namespace leme::h5 {

std::vector<Column> fieldColumns(const std::vector<const Field*>& fields) {
    std::vector<Column> columns;
    for (const Field* f : fields) {
        const bool text = f->elementKind() == ElementKind::Text;
        for (std::size_t i = 0; i < f->count(); ++i) {
            const std::string name =
                f->count() == 1 ? f->path() : f->path() + "[" + std::to_string(i) + "]";
            columns.push_back({name, text, f->meta().unit, f->meta().description});
        }
    }
    return columns;
}

double secondsValue(Nanoseconds time) {
    const std::string text = formatSeconds(time);
    double value = 0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    return value;
}

void appendFieldValues(const Field& field, std::vector<double>& numbers,
                       std::vector<std::string>& texts) {
    for (std::size_t i = 0; i < field.count(); ++i) {
        if (field.elementKind() == ElementKind::Text) {
            FieldString v;
            std::memcpy(&v, field.effectiveElement(i), sizeof v);
            texts.emplace_back(v.view());
        } else {
            numbers.push_back(field.elementAsDouble(i));
        }
    }
}

namespace {
template <typename T>
T load(const std::byte* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
}  // namespace

void appendFieldValues(const Field& field, const std::byte* bytes, std::vector<double>& numbers,
                       std::vector<std::string>& texts) {
    const std::size_t size = elementSize(field.elementKind());
    for (std::size_t i = 0; i < field.count(); ++i) {
        const std::byte* p = bytes + i * size;
        switch (field.elementKind()) {
            case ElementKind::Bool:
                numbers.push_back(load<bool>(p) ? 1.0 : 0.0);
                break;
            case ElementKind::Int32:
                numbers.push_back(load<std::int32_t>(p));
                break;
            case ElementKind::Int64:
                numbers.push_back(static_cast<double>(load<std::int64_t>(p)));
                break;
            case ElementKind::Double:
                numbers.push_back(load<double>(p));
                break;
            case ElementKind::Text:
                texts.emplace_back(load<FieldString>(p).view());
                break;
        }
    }
}

}  // namespace leme::h5
