#include "kernel/sim_time.h"

#include <cmath>
#include <cstdlib>

namespace leme {

Nanoseconds secondsToNanoseconds(double seconds) {
    return static_cast<Nanoseconds>(std::llround(seconds * 1e9));
}

double nanosecondsToSeconds(Nanoseconds ns) {
    // Split to keep full precision for large times.
    const Nanoseconds whole = ns / kNanosecondsPerSecond;
    const Nanoseconds frac = ns % kNanosecondsPerSecond;
    return static_cast<double>(whole) + static_cast<double>(frac) * 1e-9;
}

std::optional<Nanoseconds> parseSeconds(std::string_view text) {
    if (text.empty()) return std::nullopt;
    bool negative = false;
    std::size_t i = 0;
    if (text[0] == '-' || text[0] == '+') {
        negative = text[0] == '-';
        ++i;
    }
    Nanoseconds whole = 0;
    bool anyDigit = false;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
        if (whole > INT64_MAX / kNanosecondsPerSecond) return std::nullopt;
        whole = whole * 10 + (text[i] - '0');
        anyDigit = true;
    }
    Nanoseconds frac = 0;
    if (i < text.size() && text[i] == '.') {
        ++i;
        int digits = 0;
        for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) {
            if (digits >= 9) return std::nullopt;  // finer than a nanosecond
            frac = frac * 10 + (text[i] - '0');
            anyDigit = true;
        }
        for (; digits < 9; ++digits) frac *= 10;
    }
    if (!anyDigit || i != text.size()) return std::nullopt;
    constexpr Nanoseconds kMaxWhole = INT64_MAX / kNanosecondsPerSecond;
    if (whole > kMaxWhole || (whole == kMaxWhole && frac > INT64_MAX % kNanosecondsPerSecond)) {
        return std::nullopt;
    }
    const Nanoseconds total = whole * kNanosecondsPerSecond + frac;
    return negative ? -total : total;
}

std::string formatSeconds(Nanoseconds ns) {
    std::string sign = ns < 0 ? "-" : "";
    const Nanoseconds magnitude = ns < 0 ? -ns : ns;
    std::string text = sign + std::to_string(magnitude / kNanosecondsPerSecond);
    Nanoseconds frac = magnitude % kNanosecondsPerSecond;
    if (frac != 0) {
        std::string digits = std::to_string(frac);
        digits.insert(0, 9 - digits.size(), '0');
        while (digits.back() == '0') digits.pop_back();
        text += "." + digits;
    }
    return text;
}

}  // namespace leme
