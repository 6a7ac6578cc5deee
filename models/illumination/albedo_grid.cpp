#include "models/illumination/albedo_grid.h"

#include <cmath>
#include <numbers>

namespace leme::models {

void AlbedoGrid::build(std::size_t latitudeCount, std::size_t longitudeCount,
                       const Reflectivity& reflectivity) {
    constexpr double kPi = std::numbers::pi;
    latitudeCount_ = latitudeCount;
    longitudeCount_ = longitudeCount;
    const std::size_t count = latitudeCount * longitudeCount;
    normals_.resize(count);
    areas_.resize(count);
    reflectivity_.resize(count);
    sunCosine_.assign(count, 0.0);
    cellIrradiance_.assign(count, 0.0);
    lit_.clear();
    lit_.reserve(count);
    seen_.clear();
    seen_.reserve(count);
    seenDirection_.clear();
    seenDirection_.reserve(count);
    seenIrradiance_.clear();
    seenIrradiance_.reserve(count);
    const double latStep = kPi / static_cast<double>(latitudeCount);
    const double lonStep = 2.0 * kPi / static_cast<double>(longitudeCount);
    const double r2 = kEarthRadius * kEarthRadius;
    for (std::size_t row = 0; row < latitudeCount; ++row) {
        const double lat0 = -kPi / 2 + static_cast<double>(row) * latStep;
        const double lat1 = lat0 + latStep;
        const double latCentre = lat0 + 0.5 * latStep;
        // Exact area of a latitude/longitude box on the sphere.
        const double area = r2 * lonStep * (std::sin(lat1) - std::sin(lat0));
        for (std::size_t column = 0; column < longitudeCount; ++column) {
            const double lon0 = -kPi + static_cast<double>(column) * lonStep;
            const double lonCentre = lon0 + 0.5 * lonStep;
            const std::size_t cell = row * longitudeCount + column;
            normals_[cell] = {std::cos(latCentre) * std::cos(lonCentre),
                              std::cos(latCentre) * std::sin(lonCentre), std::sin(latCentre)};
            areas_[cell] = area;
            reflectivity_[cell] = reflectivity(lat0, lat1, lon0, lon0 + lonStep);
        }
    }
}

void AlbedoGrid::markLit(const Eigen::Vector3d& sunDirection) {
    for (std::uint32_t cell : lit_) sunCosine_[cell] = 0.0;
    lit_.clear();
    const std::size_t count = size();
    for (std::size_t cell = 0; cell < count; ++cell) {
        const double c = normals_[cell].dot(sunDirection);
        if (c > 0.0) {
            sunCosine_[cell] = c;
            lit_.push_back(static_cast<std::uint32_t>(cell));
        }
    }
}

AlbedoGrid::Reflection AlbedoGrid::reflect(const Eigen::Vector3d& spacecraft,
                                           double sunIrradiance) {
    for (std::uint32_t cell : seen_) cellIrradiance_[cell] = 0.0;
    seen_.clear();
    seenDirection_.clear();
    seenIrradiance_.clear();
    Reflection result;
    // A cell is above the spacecraft's horizon when n . r > R.
    const double radius = kEarthRadius;
    const double scale = sunIrradiance / std::numbers::pi;
    for (std::uint32_t cell : lit_) {
        const Eigen::Vector3d& n = normals_[cell];
        const double height = n.dot(spacecraft) - radius;
        if (height <= 0.0) continue;
        const Eigen::Vector3d toCell = radius * n - spacecraft;
        const double d2 = toCell.squaredNorm();
        const double d = std::sqrt(d2);
        const double satelliteCosine = height / d;
        const double e =
            scale * reflectivity_[cell] * areas_[cell] * sunCosine_[cell] * satelliteCosine / d2;
        cellIrradiance_[cell] = e;
        seen_.push_back(cell);
        seenDirection_.push_back(toCell / d);
        seenIrradiance_.push_back(e);
        result.irradiance += e;
        result.vector += (e / d) * toCell;
    }
    result.seenCount = seen_.size();
    return result;
}

double AlbedoGrid::planeIrradiance(const Eigen::Vector3d& normal) const {
    double total = 0.0;
    for (std::size_t k = 0; k < seenDirection_.size(); ++k) {
        const double c = normal.dot(seenDirection_[k]);
        if (c > 0.0) total += seenIrradiance_[k] * c;
    }
    return total;
}

}  // namespace leme::models
