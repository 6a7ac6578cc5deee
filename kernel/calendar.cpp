#include "kernel/calendar.h"

#include <array>
#include <charconv>
#include <cstdio>
#include <limits>

namespace leme {

namespace {

constexpr std::int64_t kSecondsPerDay = 86400;

// Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
std::int64_t daysFromCivil(std::int64_t y, unsigned m, unsigned d) {
    y -= m <= 2;
    const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
    const auto yoe = static_cast<unsigned>(y - era * 400);
    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

struct Civil {
    std::int64_t year;
    unsigned month;
    unsigned day;
};

Civil civilFromDays(std::int64_t z) {
    z += 719468;
    const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
    const auto doe = static_cast<unsigned>(z - era * 146097);
    const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const std::int64_t y = static_cast<std::int64_t>(yoe) + era * 400;
    const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const unsigned mp = (5 * doy + 2) / 153;
    const unsigned d = doy - (153 * mp + 2) / 5 + 1;
    const unsigned m = mp < 10 ? mp + 3 : mp - 9;
    return {y + (m <= 2), m, d};
}

// UTC seconds from 2000-01-01T00:00:00 counted without leap seconds ("UTC days × 86400").
constexpr std::int64_t kDays1970To2000 = 10957;

struct LeapStep {
    std::int64_t utcSecondsFrom2000;  // start of the day the new offset applies
    int taiMinusUtc;
};

// IERS leap seconds since 1972 (TAI - UTC from that UTC date on).
const std::array<LeapStep, 28>& leapTable() {
    static const std::array<LeapStep, 28> table = [] {
        const int dates[28][3] = {
            {1972, 1, 1}, {1972, 7, 1}, {1973, 1, 1}, {1974, 1, 1}, {1975, 1, 1}, {1976, 1, 1},
            {1977, 1, 1}, {1978, 1, 1}, {1979, 1, 1}, {1980, 1, 1}, {1981, 7, 1}, {1982, 7, 1},
            {1983, 7, 1}, {1985, 7, 1}, {1988, 1, 1}, {1990, 1, 1}, {1991, 1, 1}, {1992, 7, 1},
            {1993, 7, 1}, {1994, 7, 1}, {1996, 1, 1}, {1997, 7, 1}, {1999, 1, 1}, {2006, 1, 1},
            {2009, 1, 1}, {2012, 7, 1}, {2015, 7, 1}, {2017, 1, 1}};
        std::array<LeapStep, 28> t{};
        for (int i = 0; i < 28; ++i) {
            const std::int64_t days = daysFromCivil(dates[i][0], static_cast<unsigned>(dates[i][1]),
                                                    static_cast<unsigned>(dates[i][2])) -
                                      kDays1970To2000;
            t[static_cast<std::size_t>(i)] = {days * kSecondsPerDay, 10 + i};
        }
        return t;
    }();
    return table;
}

int leapForUtcSeconds(std::int64_t utcSeconds) {
    int offset = 10;  // before 1972 the table does not apply; keep the first value
    for (const auto& step : leapTable()) {
        if (utcSeconds >= step.utcSecondsFrom2000) offset = step.taiMinusUtc;
    }
    return offset;
}

bool readNumber(std::string_view text, std::size_t pos, std::size_t len, int& out) {
    if (pos + len > text.size()) return false;
    for (std::size_t i = pos; i < pos + len; ++i) {
        if (text[i] < '0' || text[i] > '9') return false;
    }
    std::from_chars(text.data() + pos, text.data() + pos + len, out);
    return true;
}

}  // namespace

std::optional<TaiNanoseconds> parseUtc(std::string_view text) {
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
    if (!readNumber(text, 0, 4, year) || text.size() < 20 || text[4] != '-' ||
        !readNumber(text, 5, 2, month) || text[7] != '-' || !readNumber(text, 8, 2, day) ||
        text[10] != 'T' || !readNumber(text, 11, 2, hour) || text[13] != ':' ||
        !readNumber(text, 14, 2, minute) || text[16] != ':' || !readNumber(text, 17, 2, second)) {
        return std::nullopt;
    }
    std::size_t pos = 19;
    std::int64_t fraction = 0;
    if (pos < text.size() && text[pos] == '.') {
        ++pos;
        int digits = 0;
        while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') {
            if (digits == 9) return std::nullopt;
            fraction = fraction * 10 + (text[pos] - '0');
            ++digits;
            ++pos;
        }
        if (digits == 0) return std::nullopt;
        for (; digits < 9; ++digits) fraction *= 10;
    }
    if (pos + 1 != text.size() || text[pos] != 'Z') return std::nullopt;
    static const int daysInMonth[12] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leapYear = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    if (month < 1 || month > 12 || day < 1 || day > daysInMonth[month - 1] ||
        (month == 2 && day == 29 && !leapYear) || hour > 23 || minute > 59 || second > 59) {
        return std::nullopt;
    }
    const std::int64_t days =
        daysFromCivil(year, static_cast<unsigned>(month), static_cast<unsigned>(day)) -
        kDays1970To2000;
    const std::int64_t utcSeconds = days * kSecondsPerDay + hour * 3600 + minute * 60 + second;
    const std::int64_t taiSeconds = utcSeconds + leapForUtcSeconds(utcSeconds) - 32;
    // Nanoseconds in an int64 reach 292 years either side of 2000: a year 1007 epoch overflowed
    // (found by tests/fuzz/fuzz_scenario).
    constexpr std::int64_t kMaxSeconds =
        (std::numeric_limits<std::int64_t>::max() - kNanosecondsPerSecond) / kNanosecondsPerSecond;
    if (taiSeconds > kMaxSeconds || taiSeconds < -kMaxSeconds) return std::nullopt;
    // 32 s = TAI - UTC at 2000-01-01, so that the count is zero at 2000-01-01T00:00:00 UTC.
    return taiSeconds * kNanosecondsPerSecond + fraction;
}

int leapSecondsAt(TaiNanoseconds tai) {
    // Find the UTC second whose offset maps to this TAI second.
    const std::int64_t taiSeconds =
        (tai >= 0 ? tai : tai - (kNanosecondsPerSecond - 1)) / kNanosecondsPerSecond + 32;
    int offset = 10;
    for (const auto& step : leapTable()) {
        if (taiSeconds - step.taiMinusUtc >= step.utcSecondsFrom2000) offset = step.taiMinusUtc;
    }
    return offset;
}

std::string formatUtc(TaiNanoseconds tai) {
    const int leap = leapSecondsAt(tai);
    std::int64_t ns = tai + static_cast<std::int64_t>(32 - leap) * kNanosecondsPerSecond;
    std::int64_t seconds = ns / kNanosecondsPerSecond;
    std::int64_t fraction = ns % kNanosecondsPerSecond;
    if (fraction < 0) {
        fraction += kNanosecondsPerSecond;
        --seconds;
    }
    std::int64_t days = seconds / kSecondsPerDay;
    std::int64_t secondOfDay = seconds % kSecondsPerDay;
    if (secondOfDay < 0) {
        secondOfDay += kSecondsPerDay;
        --days;
    }
    const Civil c = civilFromDays(days + kDays1970To2000);
    char buffer[64];
    std::snprintf(
        buffer, sizeof buffer, "%04lld-%02u-%02uT%02lld:%02lld:%02lld",
        static_cast<long long>(c.year), c.month, c.day, static_cast<long long>(secondOfDay / 3600),
        static_cast<long long>(secondOfDay / 60 % 60), static_cast<long long>(secondOfDay % 60));
    std::string text = buffer;
    if (fraction != 0) {
        std::string digits = std::to_string(fraction);
        digits.insert(0, 9 - digits.size(), '0');
        while (digits.back() == '0') digits.pop_back();
        text += "." + digits;
    }
    return text + "Z";
}

double julianDateTt(TaiNanoseconds tai) {
    // JD 2451544.5 is 2000-01-01T00:00:00 on any scale; the count starts at that UTC instant,
    // when the TAI clock read 00:00:32.
    return 2451544.5 + (nanosecondsToSeconds(tai) + 32.0 + kTtMinusTaiSeconds) / 86400.0;
}

double julianDateUtc(TaiNanoseconds tai) {
    return 2451544.5 + (nanosecondsToSeconds(tai) - (leapSecondsAt(tai) - 32)) / 86400.0;
}

}  // namespace leme
