#pragma once
// The storage of a string field: a fixed-capacity, NUL-terminated character buffer, so a string
// is one fixed-size element like every other field and links, snapshots, frames and recordings
// copy it as bytes with no allocation on the simulation thread.

#include <array>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

namespace leme {

struct FieldString {
    static constexpr std::size_t kCapacity = 256;  // bytes, the terminating NUL included
    static constexpr std::size_t kMaxLength = kCapacity - 1;

    std::array<char, kCapacity> chars{};

    FieldString() = default;
    FieldString(std::string_view text) { assign(text); }  // NOLINT: implicit on purpose

    // Keeps the first kMaxLength characters; Field::set refuses longer text before it gets here.
    void assign(std::string_view text) {
        chars.fill('\0');
        std::memcpy(chars.data(), text.data(), text.size() < kMaxLength ? text.size() : kMaxLength);
    }
    // Bounded: a buffer read from a damaged file need not hold its terminating NUL.
    std::string_view view() const { return {chars.data(), strnlen(chars.data(), chars.size())}; }
    std::string str() const { return std::string(view()); }
    bool empty() const { return chars[0] == '\0'; }
    bool operator==(const FieldString& other) const { return view() == other.view(); }
};

}  // namespace leme
