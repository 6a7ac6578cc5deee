#pragma once
// A sensor's own seeded source of Gaussian noise: std::mt19937_64 seeded from the model's seed
// parameter, reseeded when that parameter is steered to a new value. The generator state goes
// into snapshots so a restored run draws the same numbers.

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "kernel/persist.h"

namespace leme::models {

class GaussianNoise {
  public:
    // Reseeds if `seed` differs from the seed in use (or nothing was seeded yet).
    void useSeed(std::int64_t seed);
    // Three independent draws, each with standard deviation `sigma` and zero mean.
    Eigen::Vector3d draw3(double sigma);

    void store(StateWriter& writer) const;
    void restore(StateReader& reader);

  private:
    std::mt19937_64 engine_;
    std::int64_t seed_ = 0;
    bool seeded_ = false;
};

}  // namespace leme::models
