#include "models/illumination/albedo_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace leme::models {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kArcMargin = 1.0;  // column: far above the rounding of an arc's ends (1e-8 rad)
}  // namespace

void AlbedoGrid::build(std::size_t latitudeCount, std::size_t longitudeCount,
                       const Reflectivity& reflectivity) {
    latitudeCount_ = latitudeCount;
    longitudeCount_ = longitudeCount;
    const std::size_t count = latitudeCount * longitudeCount;
    normals_.resize(count);
    areas_.resize(count);
    reflectivity_.resize(count);
    rowSin_.resize(latitudeCount);
    rowCos_.resize(latitudeCount);
    latitudeStep_ = kPi / static_cast<double>(latitudeCount);
    longitudeStep_ = 2.0 * kPi / static_cast<double>(longitudeCount);
    const double r2 = kEarthRadius * kEarthRadius;
    for (std::size_t row = 0; row < latitudeCount; ++row) {
        const double lat0 = -kPi / 2 + static_cast<double>(row) * latitudeStep_;
        const double lat1 = lat0 + latitudeStep_;
        const double latCentre = lat0 + 0.5 * latitudeStep_;
        rowSin_[row] = std::sin(latCentre);
        rowCos_[row] = std::cos(latCentre);
        // Exact area of a latitude/longitude box on the sphere.
        const double area = r2 * longitudeStep_ * (std::sin(lat1) - std::sin(lat0));
        for (std::size_t column = 0; column < longitudeCount; ++column) {
            const double lon0 = -kPi + static_cast<double>(column) * longitudeStep_;
            const double lonCentre = lon0 + 0.5 * longitudeStep_;
            const std::size_t cell = row * longitudeCount + column;
            normals_[cell] = {std::cos(latCentre) * std::cos(lonCentre),
                              std::cos(latCentre) * std::sin(lonCentre), std::sin(latCentre)};
            areas_[cell] = area;
            reflectivity_[cell] = reflectivity(lat0, lat1, lon0, lon0 + longitudeStep_);
        }
    }
    sun_.setZero();
    litCount_ = 0;
}

AlbedoGrid::Test::Test(const Eigen::Vector3d& direction, double limit)
    : a(direction),
      threshold(limit),
      rho(std::hypot(direction.x(), direction.y())),
      centre(std::atan2(direction.y(), direction.x())),
      // The normals are rounded otherwise than the arcs' formula: decide nothing closer.
      tolerance(1e-9 * (direction.norm() + std::abs(limit))) {}

AlbedoGrid::Arc AlbedoGrid::arc(std::size_t row, const Test& test, Arc* inner) const {
    if (inner) *inner = {};
    // a . n = cos(lat) rho cos(lon - lon_a) + sin(lat) a_z, rho = |a_xy|.
    const double across = rowCos_[row] * test.rho;
    const double along = rowSin_[row] * test.a.z();
    if (along + across <= test.threshold - test.tolerance) return {};
    if (along - across > test.threshold + test.tolerance) return {Arc::Sure};
    if (across <= test.tolerance) return {Arc::Whole};
    const double halfWidth = std::acos(std::clamp((test.threshold - along) / across, -1.0, 1.0));
    const double margin = kArcMargin * longitudeStep_;
    // Column j's centre is at -pi + (j + 1/2) step.
    const auto span = [&](double half) {
        const auto column = [&](double lon) { return (lon + kPi) / longitudeStep_ - 0.5; };
        return Arc{Arc::Span, static_cast<long>(std::ceil(column(test.centre - half))),
                   static_cast<long>(std::floor(column(test.centre + half)))};
    };
    if (halfWidth + margin >= kPi) return {Arc::Whole};
    const Arc outer = span(halfWidth + margin);
    if (outer.hi < outer.lo) return {};
    if (outer.hi - outer.lo + 1 >= static_cast<long>(longitudeCount_)) return {Arc::Whole};
    if (inner && halfWidth > margin) {
        const Arc sure = span(halfWidth - margin);
        if (sure.lo <= sure.hi && sure.lo >= outer.lo && sure.hi <= outer.hi) *inner = sure;
    }
    return outer;
}

AlbedoGrid::Ranges AlbedoGrid::ranges(const Arc& a) const {
    Ranges r;
    const long columns = static_cast<long>(longitudeCount_);
    if (a.kind == Arc::None) return r;
    if (a.kind != Arc::Span) {
        r.end[0] = longitudeCount_;
        r.count = 1;
        return r;
    }
    const long length = a.hi - a.lo + 1;
    const long lo = ((a.lo % columns) + columns) % columns;
    if (lo + length <= columns) {
        r.first[0] = static_cast<std::size_t>(lo);
        r.end[0] = static_cast<std::size_t>(lo + length);
        r.count = 1;
    } else {  // wraps round -180 deg: the low columns come first, in cell order
        r.end[0] = static_cast<std::size_t>(lo + length - columns);
        r.first[1] = static_cast<std::size_t>(lo);
        r.end[1] = longitudeCount_;
        r.count = 2;
    }
    return r;
}

std::size_t AlbedoGrid::litInRow(std::size_t row, const Test& test) const {
    Arc inner;
    const Arc outer = arc(row, test, &inner);
    if (outer.kind == Arc::None) return 0;
    if (outer.kind == Arc::Sure) return longitudeCount_;
    const std::size_t base = row * longitudeCount_;
    const long columns = static_cast<long>(longitudeCount_);
    auto lit = [&](long j) -> std::size_t {  // j within a row of either side of the row
        const long column = j < 0 ? j + columns : (j >= columns ? j - columns : j);
        return normals_[base + static_cast<std::size_t>(column)].dot(sun_) > 0.0 ? 1 : 0;
    };
    std::size_t count = 0;
    if (outer.kind == Arc::Whole) {
        for (long j = 0; j < columns; ++j) count += lit(j);
        return count;
    }
    if (inner.kind != Arc::Span) {
        for (long j = outer.lo; j <= outer.hi; ++j) count += lit(j);
        return count;
    }
    // Inside the narrowed arc every cell is lit; only the few at each end are tested.
    count = static_cast<std::size_t>(inner.hi - inner.lo + 1);
    for (long j = outer.lo; j < inner.lo; ++j) count += lit(j);
    for (long j = inner.hi + 1; j <= outer.hi; ++j) count += lit(j);
    return count;
}

void AlbedoGrid::beginMarkLit(const Eigen::Vector3d& sunDirection, std::size_t parts) {
    sun_ = sunDirection;
    litParts_.assign(std::max<std::size_t>(parts, 1), 0);
}

void AlbedoGrid::markLitPart(std::size_t part) {
    if (sun_.squaredNorm() == 0.0) return;  // no Sun: nothing lit
    const Test lit(sun_, 0.0);
    const std::size_t parts = litParts_.size();
    std::size_t count = 0;
    for (std::size_t row = latitudeCount_ * part / parts; row < latitudeCount_ * (part + 1) / parts;
         ++row) {
        count += litInRow(row, lit);
    }
    litParts_[part] = count;
}

void AlbedoGrid::finishMarkLit() {
    litCount_ = 0;
    for (std::size_t count : litParts_) litCount_ += count;  // integers: any order, same sum
}

void AlbedoGrid::markLit(const Eigen::Vector3d& sunDirection) {
    beginMarkLit(sunDirection, 1);
    markLitPart(0);
    finishMarkLit();
}

void AlbedoGrid::beginReflect(const Eigen::Vector3d& spacecraft, double sunIrradiance,
                              const SensorNormals& sensors, std::size_t bands) {
    spacecraft_ = spacecraft;
    scale_ = sunIrradiance / kPi;
    sensors_ = sensors;
    bands = std::max<std::size_t>(bands, 1);
    while (bands_.size() > bands) {
        spareBands_.push_back(std::move(bands_.back()));
        bands_.pop_back();
    }
    while (bands_.size() < bands) {
        if (spareBands_.empty()) {
            bands_.emplace_back();
        } else {
            bands_.push_back(std::move(spareBands_.back()));
            spareBands_.pop_back();
        }
    }
    // The rows of the cap above the spacecraft's horizon (angular radius acos(R / r)), plus one
    // on each side, shared out among the bands.
    std::size_t firstRow = 0, endRow = 0;
    const double r = spacecraft.norm();
    if (r > kEarthRadius) {
        const double cap = std::acos(kEarthRadius / r);
        const double latitude = std::asin(std::clamp(spacecraft.z() / r, -1.0, 1.0));
        const auto row = [&](double lat) { return (lat + kPi / 2) / latitudeStep_; };
        const double lo = std::floor(row(latitude - cap)) - 1.0;
        const double hi = std::ceil(row(latitude + cap)) + 1.0;
        firstRow = static_cast<std::size_t>(std::max(0.0, lo));
        endRow = static_cast<std::size_t>(std::clamp(hi, 0.0, static_cast<double>(latitudeCount_)));
        if (endRow < firstRow) endRow = firstRow;
    }
    // Each row's columns above the horizon, found once here; the bands get as many cells each as
    // the rows allow (equal rows would give the cap's middle bands three times its edges' work,
    // and the thread with the last of them would keep the others waiting).
    const Test seen(spacecraft, kEarthRadius);
    capFirstRow_ = firstRow;
    capRanges_.clear();
    capCells_.assign(1, 0);  // cells in the cap's rows before each row
    for (std::size_t row = firstRow; row < endRow; ++row) {
        const Ranges& columns = capRanges_.emplace_back(ranges(arc(row, seen)));
        std::size_t cells = 0;
        for (int k = 0; k < columns.count; ++k) cells += columns.end[k] - columns.first[k];
        capCells_.push_back(capCells_.back() + cells);
    }
    const std::size_t total = capCells_.back();
    std::size_t row = firstRow;
    for (std::size_t b = 0; b < bands; ++b) {
        Band& band = bands_[b];
        band.firstRow = row;
        // The first row whose cells before it reach this band's share of the cap.
        const std::size_t share = total * (b + 1) / bands;
        while (row < endRow && capCells_[row - firstRow] < share) ++row;
        if (b + 1 == bands) row = endRow;
        band.endRow = row;
        band.sum = {};
        band.direction.clear();
        band.irradiance.clear();
    }
}

void AlbedoGrid::reflectBand(std::size_t index) {
    Band& band = bands_[index];
    // The sums in locals, stored once at the end: bands side by side in memory are written by
    // different threads, and a store per cell would bounce their cache lines between cores.
    double irradiance = 0.0;
    Eigen::Vector3d vector(0.0, 0.0, 0.0);
    std::vector<Eigen::Vector3d>& directions = band.direction;
    std::vector<double>& irradiances = band.irradiance;
    // A cell is above the spacecraft's horizon when n . r > R.
    const double radius = kEarthRadius;
    const Eigen::Vector3d spacecraft = spacecraft_;
    const Eigen::Vector3d sun = sun_;
    const double scale = scale_;
    for (std::size_t row = band.firstRow; row < band.endRow; ++row) {
        const Ranges& columns = capRanges_[row - capFirstRow_];
        const std::size_t base = row * longitudeCount_;
        for (int k = 0; k < columns.count; ++k) {
            for (std::size_t cell = base + columns.first[k]; cell < base + columns.end[k]; ++cell) {
                const Eigen::Vector3d& n = normals_[cell];
                const double height = n.dot(spacecraft) - radius;
                if (height <= 0.0) continue;
                const double sunCosine = n.dot(sun);
                if (!(sunCosine > 0.0)) continue;
                const Eigen::Vector3d toCell = radius * n - spacecraft;
                const double d2 = toCell.squaredNorm();
                const double d = std::sqrt(d2);
                const double satelliteCosine = height / d;
                const double e =
                    scale * reflectivity_[cell] * areas_[cell] * sunCosine * satelliteCosine / d2;
                directions.push_back(toCell / d);
                irradiances.push_back(e);
                irradiance += e;
                vector += (e / d) * toCell;
            }
        }
    }
    Reflection& result = band.sum;
    result.irradiance = irradiance;
    result.vector = vector;
    result.seenCount = irradiances.size();
    for (std::size_t i = 0; i < kSensors; ++i) {
        const Eigen::Vector3d& normal = sensors_[i];
        double total = 0.0;
        for (std::size_t k = 0; k < directions.size(); ++k) {
            const double c = normal.dot(directions[k]);
            if (c > 0.0) total += irradiances[k] * c;
        }
        result.sensors[i] = total;
    }
}

AlbedoGrid::Reflection AlbedoGrid::finishReflect() const {
    if (bands_.size() == 1) return bands_.front().sum;  // the bits of the cell-order sums
    Reflection total;
    for (const Band& band : bands_) {
        total.irradiance += band.sum.irradiance;
        total.vector += band.sum.vector;
        total.seenCount += band.sum.seenCount;
        for (std::size_t i = 0; i < kSensors; ++i) total.sensors[i] += band.sum.sensors[i];
    }
    return total;
}

AlbedoGrid::Reflection AlbedoGrid::reflect(const Eigen::Vector3d& spacecraft, double sunIrradiance,
                                           const SensorNormals& sensors) {
    beginReflect(spacecraft, sunIrradiance, sensors, 1);
    reflectBand(0);
    return finishReflect();
}

}  // namespace leme::models
