#include "batch/random_draw.h"

#include <cmath>
#include <numbers>

namespace leme::batch {

namespace {
// SplitMix64's output function (Steele, Lea, Flood 2014): a bijection that scrambles all bits.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}
}  // namespace

double uniformDraw(std::uint64_t seed, std::uint64_t run, std::uint64_t parameter,
                   std::uint64_t which) {
    const std::uint64_t bits = mix(mix(mix(mix(seed) ^ run) ^ parameter) ^ which);
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

double normalDraw(std::uint64_t seed, std::uint64_t run, std::uint64_t parameter) {
    const double u1 = 1.0 - uniformDraw(seed, run, parameter, 0);  // (0, 1]: log is finite
    const double u2 = uniformDraw(seed, run, parameter, 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace leme::batch
