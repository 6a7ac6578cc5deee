#pragma once
// The Earth as a latitude/longitude grid of reflecting cells (Bhanderi 2005), in the Earth-fixed
// frame. Everything that depends only on the grid (cell normals, areas, reflectivity) is computed
// once per build, so the per-step work is two dot products to skip a cell and a few flops for
// each cell that is both lit and seen.
//
// A lit cell seen from the spacecraft sends it, on a surface facing the cell,
//   E = rho * E_sun * A * cos(theta_sun) * cos(theta_sat) / (pi * d^2)
// (Lambertian radiance rho E_sun cos(theta_sun) / pi times the cell's solid angle
// A cos(theta_sat) / d^2). The albedo vector sums E times the unit vector from the spacecraft to
// the cell, so a plate of normal n that sees every such cell receives n . vector.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace leme::models {

class AlbedoGrid {
  public:
    static constexpr double kEarthRadius = 6371008.8;  // m, IUGG mean radius

    // Reflectivity of the box [lat0, lat1] x [lon0, lon1] (rad).
    using Reflectivity = std::function<double(double, double, double, double)>;

    void build(std::size_t latitudeCount, std::size_t longitudeCount,
               const Reflectivity& reflectivity);

    std::size_t size() const { return areas_.size(); }
    std::size_t latitudeCount() const { return latitudeCount_; }
    std::size_t longitudeCount() const { return longitudeCount_; }
    // Cell index = latitude row (0 at the South Pole) * longitudeCount + longitude column
    // (0 at -180 deg).
    const Eigen::Vector3d& normal(std::size_t cell) const { return normals_[cell]; }
    double area(std::size_t cell) const { return areas_[cell]; }
    double reflectivity(std::size_t cell) const { return reflectivity_[cell]; }

    // AlbedoMain: the cells the Sun lights (direction to the Sun, Earth-fixed, unit).
    void markLit(const Eigen::Vector3d& sunDirection);
    std::size_t litCount() const { return lit_.size(); }
    // cos(theta_sun) of a cell, 0 when dark.
    double sunCosine(std::size_t cell) const { return sunCosine_[cell]; }

    // AlbedoSC: the lit cells seen from the spacecraft (position, Earth-fixed, m) and the
    // irradiance they send it. Fills cellIrradiance(cell) (0 for cells not both lit and seen).
    struct Reflection {
        double irradiance = 0.0;                // W/m^2, sum of E
        Eigen::Vector3d vector{0.0, 0.0, 0.0};  // W/m^2, Earth-fixed
        std::size_t seenCount = 0;
    };
    Reflection reflect(const Eigen::Vector3d& spacecraft, double sunIrradiance);
    double cellIrradiance(std::size_t cell) const { return cellIrradiance_[cell]; }
    // Irradiance on a plate of outward normal n (Earth-fixed, unit) from the cells of the last
    // reflect() in front of it: sum of E * max(0, n . u), u the unit vector to the cell. This is
    // what one sensor sees (thesis 6.11), unlike n . vector, which also counts cells behind it.
    double planeIrradiance(const Eigen::Vector3d& normal) const;

  private:
    std::size_t latitudeCount_ = 0;
    std::size_t longitudeCount_ = 0;
    std::vector<Eigen::Vector3d> normals_;
    std::vector<double> areas_;
    std::vector<double> reflectivity_;
    std::vector<double> sunCosine_;
    std::vector<std::uint32_t> lit_;              // indices of lit cells, capacity = size()
    std::vector<std::uint32_t> seen_;             // lit and seen at the last reflect()
    std::vector<Eigen::Vector3d> seenDirection_;  // unit vector to each of them
    std::vector<double> seenIrradiance_;          // and its E
    std::vector<double> cellIrradiance_;
};

}  // namespace leme::models
