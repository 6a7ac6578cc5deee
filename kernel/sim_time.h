#pragma once
// Simulation time is an integer count of nanoseconds (as SMP2's Duration), so that periods and
// offsets stay exact over any number of steps: 10 Hz stays 10 Hz forever.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace leme {

using Nanoseconds = std::int64_t;

inline constexpr Nanoseconds kNanosecondsPerSecond = 1'000'000'000;

// Rounds to the nearest nanosecond.
Nanoseconds secondsToNanoseconds(double seconds);
double nanosecondsToSeconds(Nanoseconds ns);

// Parses a decimal number of seconds exactly ("0.1" is exactly 100000000 ns, no binary rounding).
// Accepts an optional sign, digits, an optional fraction of up to 9 digits; no exponent.
std::optional<Nanoseconds> parseSeconds(std::string_view text);

// Shortest decimal text of a time in seconds that parseSeconds reads back exactly: "120.5", "30".
std::string formatSeconds(Nanoseconds ns);

}  // namespace leme
