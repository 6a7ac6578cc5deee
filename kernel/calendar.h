#pragma once
// UTC calendar dates, leap seconds and Julian dates for the time keeper.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "kernel/sim_time.h"

namespace leme {

// A uniform count of SI nanoseconds (TAI rate, no leap seconds) from the instant
// 2000-01-01T00:00:00 UTC, so simulation time adds to it directly.
using TaiNanoseconds = std::int64_t;

// Parses "2014-03-20T12:00:00Z" (fraction of a second allowed, "Z" required: epochs are UTC).
// Nullopt too outside what TaiNanoseconds hold, 1708 to 2291.
std::optional<TaiNanoseconds> parseUtc(std::string_view text);
// "2014-03-20T12:00:00Z", with a fraction of a second only when there is one ("...:00.25Z").
std::string formatUtc(TaiNanoseconds tai);

// TAI - UTC in seconds at that UTC instant (IERS Bulletin C; 37 s since 2017-01-01).
int leapSecondsAt(TaiNanoseconds tai);

inline constexpr double kTtMinusTaiSeconds = 32.184;

// Julian dates of an instant: JD(TT) for ephemerides, JD(UTC) for Earth rotation.
double julianDateTt(TaiNanoseconds tai);
double julianDateUtc(TaiNanoseconds tai);

}  // namespace leme
