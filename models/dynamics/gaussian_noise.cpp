#include "models/dynamics/gaussian_noise.h"

namespace leme::models {

void GaussianNoise::useSeed(std::int64_t seed) {
    if (seeded_ && seed == seed_) return;
    engine_.seed(static_cast<std::mt19937_64::result_type>(seed));
    seed_ = seed;
    seeded_ = true;
}

Eigen::Vector3d GaussianNoise::draw3(double sigma) {
    // A fresh distribution per draw: it caches a spare value, which would otherwise be state
    // outside the snapshot.
    std::normal_distribution<double> unit(0.0, 1.0);
    Eigen::Vector3d v;
    for (Eigen::Index i = 0; i < 3; ++i) v[i] = sigma * unit(engine_);
    return v;
}

void GaussianNoise::store(StateWriter& writer) const {
    writer.write(seed_);
    writer.write(seeded_);
    writer.writeEngine(engine_);
}

void GaussianNoise::restore(StateReader& reader) {
    reader.read(seed_);
    reader.read(seeded_);
    reader.readEngine(engine_);
}

}  // namespace leme::models
