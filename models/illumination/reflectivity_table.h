#pragma once
// Earth reflectivity tables for the albedo model (resources/albedo, see its README.md), loaded
// into one layout: cells of equal latitude and longitude steps, row 0 at the South Pole
// (latitude -90 deg) and column 0 at longitude -180 deg, values as fractions 0..1.
//
// File orientation, established by geography (tests/models/illumination/test_reflectivity_table
// .cpp: Greenland, Antarctica, the Sahara, the oceans):
// - TOMS .dat (earthReflectivity{Mean,Std}_{1p25x1,5x5}.dat): whitespace separated, one line per
//   LONGITUDE band, one column per LATITUDE band from +90 deg (North Pole) southwards; values in
//   percent. The two resolutions differ in longitude order: the 1.25 x 1 deg files run from
//   -180 deg EASTwards, the 5 x 5 deg files from +180 deg WESTwards (Greenland's ice, about 92 %,
//   sits at rows 104-112 of the first, 43-46 of the second; Amazon and Congo clouds agree). In this
//   ultraviolet data the deserts are dark (about 10 %), Greenland and Antarctica about 90 %, the
//   tropical oceans about 10 %.
// - CERES .csv (Earth_ALB_2018_CERES_{All,Clear}_1x1.csv): comma separated, one line per
//   LATITUDE band, from -90 deg (South Pole) northwards; one column per LONGITUDE band, from
//   -180 deg eastwards; values as fractions. Clear-sky shows the Sahara and Arabia bright (about
//   0.3), all-sky adds the clouds.

#include <cstddef>
#include <string>
#include <vector>

namespace leme::models {

class ReflectivityTable {
  public:
    ReflectivityTable() = default;
    ReflectivityTable(std::size_t latitudeCount, std::size_t longitudeCount,
                      std::vector<double> values);

    std::size_t latitudeCount() const { return latitudeCount_; }
    std::size_t longitudeCount() const { return longitudeCount_; }
    bool empty() const { return values_.empty(); }
    // Row 0 at -90 deg latitude, column 0 at -180 deg longitude.
    double at(std::size_t latitudeIndex, std::size_t longitudeIndex) const {
        return values_[latitudeIndex * longitudeCount_ + longitudeIndex];
    }
    // The value of the cell holding (latitude, longitude), rad; longitude wraps.
    double sample(double latitude, double longitude) const;
    // The area-weighted mean over a latitude/longitude box (rad; lon0 < lon1, may pass +-pi),
    // counting the table cells whose centres fall inside, or the nearest cell if none does.
    double boxMean(double latitude0, double latitude1, double longitude0, double longitude1) const;

  private:
    std::size_t latitudeCount_ = 0;
    std::size_t longitudeCount_ = 0;
    std::vector<double> values_;
};

// The directory holding albedo/ (LEME_RESOURCE_DIR, set at compile time).
std::string defaultResourceDirectory();

// Loaders; a malformed file throws std::runtime_error naming the file and line.
enum class LongitudeOrder { EastwardFrom180W, WestwardFrom180E };
// TOMS files: kTomsFineOrder for *_1p25x1.dat, kTomsCoarseOrder for *_5x5.dat.
inline constexpr LongitudeOrder kTomsFineOrder = LongitudeOrder::EastwardFrom180W;
inline constexpr LongitudeOrder kTomsCoarseOrder = LongitudeOrder::WestwardFrom180E;
ReflectivityTable loadTomsTable(const std::string& path, LongitudeOrder order);
ReflectivityTable loadCeresTable(const std::string& path);
// mean + k * std, clamped to 0..1; the tables must have the same shape.
ReflectivityTable combineMeanAndDeviation(const ReflectivityTable& mean,
                                          const ReflectivityTable& deviation, double k);

}  // namespace leme::models
