#include "kernel/field.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "kernel/field_string.h"

namespace leme {

namespace {

template <typename T>
T load(const std::byte* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    return value;
}

template <typename T>
void store(std::byte* p, T value) {
    std::memcpy(p, &value, sizeof(T));
}

bool parseInteger(const std::string& text, std::int64_t& out) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, end, out);
    return ec == std::errc() && ptr == end;
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

}  // namespace

Field::Field(std::string name, std::string path, FieldType type, std::size_t count, void* data,
             FieldMeta meta, ForcingListener* listener)
    : name_(std::move(name)),
      path_(std::move(path)),
      type_(type),
      elementKind_(elementKindOf(type)),
      count_(count),
      elementSize_(elementSize(elementKind_)),
      data_(static_cast<std::byte*>(data)),
      meta_(std::move(meta)),
      listener_(listener),
      forcedMask_(count, 0),
      forcedBytes_(count * elementSize_),
      savedBytes_(count * elementSize_) {}

Result Field::convertItem(const std::string& item, std::size_t element, std::byte* out) const {
    const std::string where =
        element < count_ && count_ > 1 ? path_ + "[" + std::to_string(element) + "]" : path_;
    switch (elementKind_) {
        case ElementKind::Bool:
            if (item == "true" || item == "false") {
                store<bool>(out, item == "true");
                return Result::success();
            }
            return Result::failure(where + ": expected true or false, got " + quoted(item));
        case ElementKind::Int32:
        case ElementKind::Int64: {
            std::int64_t value = 0;
            if (!parseInteger(item, value)) {
                if (type_ == FieldType::Enum) {
                    bool found = false;
                    for (std::size_t i = 0; i < meta_.enumNames.size() && !found; ++i) {
                        found = meta_.enumNames[i] == item;
                        if (found) value = static_cast<std::int64_t>(i);
                    }
                    if (!found) {
                        std::string names;
                        for (const auto& n : meta_.enumNames)
                            names += (names.empty() ? "" : ", ") + n;
                        return Result::failure(where + ": " + quoted(item) +
                                               " is not one of the values " + names);
                    }
                } else {
                    return Result::failure(where + ": expected an integer, got " + quoted(item));
                }
            }
            if (type_ == FieldType::Enum &&
                (value < 0 || value >= static_cast<std::int64_t>(meta_.enumNames.size()))) {
                return Result::failure(where + ": " + item + " is outside the enumeration 0.." +
                                       std::to_string(meta_.enumNames.size()) + "-1");
            }
            if (elementKind_ == ElementKind::Int32 && (value < INT32_MIN || value > INT32_MAX)) {
                return Result::failure(where + ": " + item + " does not fit in an int32");
            }
            const auto asDouble = static_cast<double>(value);
            if (asDouble < meta_.min || asDouble > meta_.max) {
                return Result::failure(where + ": " + item + " is outside the range [" +
                                       formatDouble(meta_.min) + ", " + formatDouble(meta_.max) +
                                       "]");
            }
            if (elementKind_ == ElementKind::Int32) {
                store<std::int32_t>(out, static_cast<std::int32_t>(value));
            } else {
                store<std::int64_t>(out, value);
            }
            return Result::success();
        }
        case ElementKind::Double: {
            double value = 0;
            const char* begin = item.data();
            const char* end = begin + item.size();
            if (begin != end && *begin == '+') ++begin;
            auto [ptr, ec] = std::from_chars(begin, end, value);
            if (ec == std::errc::result_out_of_range) {
                return Result::failure(where + ": " + item + " is out of the range of a double");
            }
            if (ec != std::errc() || ptr != end) {
                return Result::failure(where + ": expected a number, got " + quoted(item));
            }
            if (!std::isfinite(value)) {
                return Result::failure(where + ": NaN and infinity are not allowed");
            }
            if (value < meta_.min || value > meta_.max) {
                return Result::failure(where + ": " + item + " is outside the range [" +
                                       formatDouble(meta_.min) + ", " + formatDouble(meta_.max) +
                                       "]");
            }
            store<double>(out, value);
            return Result::success();
        }
        case ElementKind::Text: {
            if (item.size() > FieldString::kMaxLength) {
                return Result::failure(where + ": the string has " + std::to_string(item.size()) +
                                       " characters, more than the " +
                                       std::to_string(FieldString::kMaxLength) + " a string holds");
            }
            if (item.find('\0') != std::string::npos) {
                return Result::failure(where + ": a string cannot hold a NUL character");
            }
            store<FieldString>(out, FieldString(item));
            return Result::success();
        }
    }
    return Result::failure(where + ": unsupported type");
}

Result Field::convert(const Literal& value, std::optional<std::size_t> element,
                      std::vector<std::byte>& bytes) const {
    if (element) {
        if (*element >= count_ || count_ == 1) {
            return Result::failure(path_ + ": element [" + std::to_string(*element) +
                                   "] does not exist (" + fieldTypeName(type_, count_) + ")");
        }
        if (value.isList) {
            return Result::failure(path_ + "[" + std::to_string(*element) +
                                   "]: expected one number, got a list");
        }
        bytes.resize(elementSize_);
        return convertItem(value.items.front(), *element, bytes.data());
    }
    if (count_ == 1) {
        if (value.isList) {
            return Result::failure(path_ + ": expected a single " + fieldTypeName(type_, 1) +
                                   ", got a list");
        }
    } else {
        if (!value.isList) {
            return Result::failure(path_ + ": expected a list of " + std::to_string(count_) +
                                   " numbers for a " + fieldTypeName(type_, count_) + ", got " +
                                   quoted(value.toText()));
        }
        if (value.items.size() != count_) {
            return Result::failure(path_ + ": expected " + std::to_string(count_) +
                                   " numbers for a " + fieldTypeName(type_, count_) + ", got " +
                                   std::to_string(value.items.size()));
        }
    }
    bytes.resize(byteSize());
    for (std::size_t i = 0; i < count_; ++i) {
        Result r = convertItem(value.items[i], i, bytes.data() + i * elementSize_);
        if (!r) return r;
    }
    return Result::success();
}

Result Field::check(const Literal& value, std::optional<std::size_t> element) const {
    std::vector<std::byte> bytes;
    return convert(value, element, bytes);
}

Result Field::refusedNow() const {
    if (meta_.refusal) {
        if (std::string why = meta_.refusal(); !why.empty()) {
            return Result::failure(path_ + ": " + why);
        }
    }
    return Result::success();
}

Result Field::set(const Literal& value, std::optional<std::size_t> element) {
    std::vector<std::byte> bytes;
    if (Result r = convert(value, element, bytes); !r) return r;
    return setBytes(bytes, element);
}

Result Field::setBytes(const std::vector<std::byte>& bytes, std::optional<std::size_t> element) {
    if (Result r = refusedNow(); !r) return r;
    const std::size_t first = element.value_or(0);
    const std::size_t n = element ? 1 : count_;
    if (first + n > count_ || bytes.size() != n * elementSize_) {
        return Result::failure(path_ + ": value of the wrong size");
    }
    for (std::size_t i = first; i < first + n; ++i) {
        if (forcedMask_[i]) {
            return Result::failure(path_ + (count_ > 1 ? "[" + std::to_string(i) + "]" : "") +
                                   ": is forced; unforce it first or force the new value");
        }
    }
    std::memcpy(data_ + first * elementSize_, bytes.data(), bytes.size());
    return Result::success();
}

Result Field::force(const Literal& value, std::optional<std::size_t> element) {
    std::vector<std::byte> bytes;
    if (Result r = convert(value, element, bytes); !r) return r;
    return forceBytes(bytes, element);
}

Result Field::forceBytes(const std::vector<std::byte>& bytes, std::optional<std::size_t> element) {
    if (Result r = refusedNow(); !r) return r;
    const std::size_t first = element.value_or(0);
    const std::size_t n = element ? 1 : count_;
    if (first + n > count_ || bytes.size() != n * elementSize_) {
        return Result::failure(path_ + ": value of the wrong size");
    }
    for (std::size_t i = first; i < first + n; ++i) {
        // Keep the value from before the first force, to give it back on unforce.
        if (!forcedMask_[i]) {
            std::memcpy(savedBytes_.data() + i * elementSize_, data_ + i * elementSize_,
                        elementSize_);
        }
        forcedMask_[i] = 1;
    }
    std::memcpy(forcedBytes_.data() + first * elementSize_, bytes.data(), bytes.size());
    if (meta_.kind != FieldKind::Output) overwriteWithForced();
    notifyForcing();
    return Result::success();
}

Result Field::unforce(std::optional<std::size_t> element) {
    if (element && (*element >= count_ || count_ == 1)) {
        return Result::failure(path_ + ": element [" + std::to_string(*element) +
                               "] does not exist (" + fieldTypeName(type_, count_) + ")");
    }
    const std::size_t first = element.value_or(0);
    const std::size_t n = element ? 1 : count_;
    for (std::size_t i = first; i < first + n; ++i) {
        // An input or parameter was pinned in the model's memory: unforcing gives back the value
        // it had before, so force then unforce leaves no trace. An output's memory was never
        // touched (the model kept computing it).
        if (forcedMask_[i] && meta_.kind != FieldKind::Output) {
            std::memcpy(data_ + i * elementSize_, savedBytes_.data() + i * elementSize_,
                        elementSize_);
        }
        forcedMask_[i] = 0;
    }
    notifyForcing();
    return Result::success();
}

void Field::notifyForcing() {
    bool any = false;
    for (unsigned char m : forcedMask_) any = any || m;
    anyForced_ = any;
    if (listener_) listener_->forcingChanged(*this);
}

const std::byte* Field::effectiveElement(std::size_t element) const {
    return forcedMask_[element] ? forcedBytes_.data() + element * elementSize_
                                : data_ + element * elementSize_;
}

const std::byte* Field::effectiveData() const {
    if (!anyForced_) return data_;
    effectiveBytes_.resize(byteSize());
    for (std::size_t i = 0; i < count_; ++i) {
        std::memcpy(effectiveBytes_.data() + i * elementSize_, effectiveElement(i), elementSize_);
    }
    return effectiveBytes_.data();
}

void Field::overwriteWithForced() {
    for (std::size_t i = 0; i < count_; ++i) {
        if (forcedMask_[i]) {
            std::memcpy(data_ + i * elementSize_, forcedBytes_.data() + i * elementSize_,
                        elementSize_);
        }
    }
}

void Field::storeState(StateWriter& writer) const {
    writer.write<std::uint64_t>(byteSize());
    for (std::size_t i = 0; i < byteSize(); ++i) writer.write(data_[i]);
    for (unsigned char m : forcedMask_) writer.write(m);
    for (std::byte b : forcedBytes_) writer.write(b);
    for (std::byte b : savedBytes_) writer.write(b);
}

void Field::restoreState(StateReader& reader) {
    if (reader.read<std::uint64_t>() != byteSize()) {
        throw std::runtime_error("snapshot: field " + path_ + " has another size");
    }
    for (std::size_t i = 0; i < byteSize(); ++i) data_[i] = reader.read<std::byte>();
    for (unsigned char& m : forcedMask_) m = reader.read<unsigned char>();
    for (std::byte& b : forcedBytes_) b = reader.read<std::byte>();
    for (std::byte& b : savedBytes_) b = reader.read<std::byte>();
    notifyForcing();
}

double Field::elementAsDouble(std::size_t element) const {
    const std::byte* p = effectiveElement(element);
    switch (elementKind_) {
        case ElementKind::Bool:
            return load<bool>(p) ? 1.0 : 0.0;
        case ElementKind::Int32:
            return load<std::int32_t>(p);
        case ElementKind::Int64:
            return static_cast<double>(load<std::int64_t>(p));
        case ElementKind::Double:
            return load<double>(p);
        case ElementKind::Text:
            return 0.0;  // a string has no numeric value (breakpoints fingerprint its text)
    }
    return 0.0;
}

std::string Field::elementText(std::size_t element) const {
    const std::byte* p = effectiveElement(element);
    switch (elementKind_) {
        case ElementKind::Bool:
            return load<bool>(p) ? "true" : "false";
        case ElementKind::Int32: {
            // An enumeration prints its name, as it is typed; an unnamed value its number.
            const auto value = load<std::int32_t>(p);
            if (type_ == FieldType::Enum && value >= 0 &&
                static_cast<std::size_t>(value) < meta_.enumNames.size()) {
                return meta_.enumNames[static_cast<std::size_t>(value)];
            }
            return std::to_string(value);
        }
        case ElementKind::Int64:
            return std::to_string(load<std::int64_t>(p));
        case ElementKind::Double:
            return formatDouble(load<double>(p));
        case ElementKind::Text:
            return quoteString(load<FieldString>(p).view());
    }
    return {};
}

std::string Field::valueText() const {
    if (count_ == 1) return elementText(0);
    std::string text = "[";
    for (std::size_t i = 0; i < count_; ++i) {
        if (i) text += ",";
        text += elementText(i);
    }
    return text + "]";
}

std::optional<FieldAddress> parseFieldAddress(const std::string& text) {
    FieldAddress address{text, std::nullopt};
    if (!text.empty() && text.back() == ']') {
        const auto open = text.rfind('[');
        if (open == std::string::npos || open + 2 > text.size() - 1) return std::nullopt;
        std::size_t index = 0;
        const char* begin = text.data() + open + 1;
        const char* end = text.data() + text.size() - 1;
        auto [ptr, ec] = std::from_chars(begin, end, index);
        if (ec != std::errc() || ptr != end) return std::nullopt;
        address.path = text.substr(0, open);
        address.element = index;
    }
    return address;
}

}  // namespace leme
