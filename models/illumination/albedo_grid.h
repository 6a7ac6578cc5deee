#pragma once
// The Earth as a latitude/longitude grid of reflecting cells (Bhanderi 2005), in the Earth-fixed
// frame. Everything that depends only on the grid (cell normals, areas, reflectivity, each row's
// latitude) is computed once per build. A step visits only the cells the spacecraft can see
// (about 5 % of the grid at 700 km): in each row of the visible cap, the arc of longitudes above
// its horizon, found from the row's latitude, widened by one cell and then tested cell by cell.
// The lit cells are counted the same way, exactly, without visiting the rows' interiors.
//
// A lit cell seen from the spacecraft sends it, on a surface facing the cell,
//   E = rho * E_sun * A * cos(theta_sun) * cos(theta_sat) / (pi * d^2)
// (Lambertian radiance rho E_sun cos(theta_sun) / pi times the cell's solid angle
// A cos(theta_sat) / d^2). The albedo vector sums E times the unit vector from the spacecraft to
// the cell, so a plate of normal n that sees every such cell receives n . vector.
//
// The sums may be split into bands of rows that threads compute at once (thesis 6.13); the bands
// are summed in order, so the bits depend on the number of bands, never on who computed them.
// One band sums in the grid's cell order.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace leme::models {

class AlbedoGrid {
  public:
    static constexpr double kEarthRadius = 6371008.8;  // m, IUGG mean radius
    static constexpr std::size_t kSensors = 8;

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

    // AlbedoMain: the direction to the Sun (Earth-fixed, unit; zero: no Sun) and the cells it
    // lights; in parts (rows), counted in any order, or all at once.
    void beginMarkLit(const Eigen::Vector3d& sunDirection, std::size_t parts);
    std::size_t markLitParts() const { return litParts_.size(); }
    void markLitPart(std::size_t part);
    void finishMarkLit();
    void markLit(const Eigen::Vector3d& sunDirection);
    std::size_t litCount() const { return litCount_; }
    // cos(theta_sun) of a cell, 0 when dark.
    double sunCosine(std::size_t cell) const {
        const double c = normals_[cell].dot(sun_);
        return c > 0.0 ? c : 0.0;
    }

    // AlbedoSC: the lit cells seen from the spacecraft (position, Earth-fixed, m), the irradiance
    // they send it, and what each sensor plate of outward normal n (Earth-fixed, unit; zero for
    // none) receives from those in front of it: sum of E * max(0, n . u), u the unit vector to
    // the cell (thesis 6.11), unlike n . vector, which also counts cells behind it.
    using SensorNormals = std::array<Eigen::Vector3d, kSensors>;
    struct Reflection {
        double irradiance = 0.0;                // W/m^2, sum of E
        Eigen::Vector3d vector{0.0, 0.0, 0.0};  // W/m^2, Earth-fixed
        std::size_t seenCount = 0;
        std::array<double, kSensors> sensors{};  // W/m^2
    };
    // In parts: begin, then every band (at once, in any order), then finish.
    void beginReflect(const Eigen::Vector3d& spacecraft, double sunIrradiance,
                      const SensorNormals& sensors, std::size_t bands);
    std::size_t bandCount() const { return bands_.size(); }
    void reflectBand(std::size_t band);
    Reflection finishReflect() const;
    // All at once, in one band.
    Reflection reflect(const Eigen::Vector3d& spacecraft, double sunIrradiance,
                       const SensorNormals& sensors = {});

  private:
    // A cache line each: threads fill neighbouring bands at once.
    struct alignas(64) Band {
        std::size_t firstRow = 0, endRow = 0;
        Reflection sum;
        std::vector<Eigen::Vector3d> direction;  // unit vector to each lit cell seen
        std::vector<double> irradiance;          // and its E
    };
    // Cells where a . n > threshold (n a cell's normal), with what does not change row to row.
    struct Test {
        Test(const Eigen::Vector3d& a, double threshold);
        Eigen::Vector3d a;
        double threshold, rho, centre, tolerance;
    };
    // Where in `row` the test may pass: nowhere, surely everywhere, anywhere (test the whole
    // row), or in the columns lo..hi (signed: they may wrap round; fewer than a row). `inner`,
    // when given, receives the columns where it surely passes (a Span, or None).
    struct Arc {
        enum Kind { None, Sure, Whole, Span } kind = None;
        long lo = 0, hi = -1;
    };
    Arc arc(std::size_t row, const Test& test, Arc* inner = nullptr) const;
    // The columns of an arc as up to two increasing ranges [first, end), in cell order.
    struct Ranges {
        std::size_t first[2] = {0, 0}, end[2] = {0, 0};
        int count = 0;
    };
    Ranges ranges(const Arc& arc) const;
    std::size_t litInRow(std::size_t row, const Test& test) const;

    std::size_t latitudeCount_ = 0;
    std::size_t longitudeCount_ = 0;
    double latitudeStep_ = 0.0, longitudeStep_ = 0.0;
    std::vector<Eigen::Vector3d> normals_;
    std::vector<double> areas_;
    std::vector<double> reflectivity_;
    std::vector<double> rowSin_, rowCos_;  // of each row's centre latitude

    Eigen::Vector3d sun_{0.0, 0.0, 0.0};
    std::size_t litCount_ = 0;
    std::vector<std::size_t> litParts_;  // lit cells in each part's rows

    Eigen::Vector3d spacecraft_{0.0, 0.0, 0.0};
    double scale_ = 0.0;  // E_sun / pi
    SensorNormals sensors_{};
    std::vector<Band> bands_;
    std::size_t capFirstRow_ = 0;        // the rows the spacecraft may see, from beginReflect:
    std::vector<Ranges> capRanges_;      // each one's columns above the horizon
    std::vector<std::size_t> capCells_;  // and the cells of the rows before it
    std::vector<Band> spareBands_;       // kept for their buffers when the count changes
};

}  // namespace leme::models
