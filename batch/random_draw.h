#pragma once
// Counter-based random numbers for Monte Carlo runs: a draw is a pure function of (seed, run,
// parameter, which), SplitMix64's mixing applied to the counter, so run K draws the same values
// in any batch, on any rank, alone (leme-batch --run K) or after a resume. Normal variates by the
// Box-Muller transform (std::log, std::sqrt, std::cos: the same bits with the same libm).

#include <cstdint>

namespace leme::batch {

// Uniform on [0, 1), 53 random bits.
double uniformDraw(std::uint64_t seed, std::uint64_t run, std::uint64_t parameter,
                   std::uint64_t which);
// Standard normal.
double normalDraw(std::uint64_t seed, std::uint64_t run, std::uint64_t parameter);

}  // namespace leme::batch
