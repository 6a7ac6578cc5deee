#include "models/illumination/reflectivity_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string_view>

#ifndef LEME_RESOURCE_DIR
#error "LEME_RESOURCE_DIR must name the resources directory (models/illumination/sources.cmake)"
#endif

namespace leme::models {

namespace {

constexpr double kPi = std::numbers::pi;

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& why) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + why);
}

// The numbers of one line, split at any of `separators`.
std::vector<double> parseLine(std::string_view text, std::string_view separators,
                              const std::string& path, std::size_t lineNumber) {
    std::vector<double> values;
    std::size_t position = 0;
    const bool commaSeparated = separators.find(',') != std::string_view::npos;
    while (position <= text.size()) {
        if (!commaSeparated) {
            position = text.find_first_not_of(" \t\r", position);
            if (position == std::string_view::npos) break;
        }
        std::size_t end = text.find_first_of(separators, position);
        if (end == std::string_view::npos) end = text.size();
        std::string_view token = text.substr(position, end - position);
        while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) {
            token.remove_suffix(1);
        }
        while (!token.empty() && token.front() == ' ') token.remove_prefix(1);
        double value = 0.0;
        const auto [rest, error] =
            std::from_chars(token.data(), token.data() + token.size(), value);
        if (token.empty() || error != std::errc{} || rest != token.data() + token.size() ||
            !std::isfinite(value)) {
            fail(path, lineNumber,
                 "column " + std::to_string(values.size() + 1) + ": not a number: '" +
                     std::string(token) + "'");
        }
        values.push_back(value);
        position = end + 1;
    }
    return values;
}

// Every non-empty line as a row of equal length.
std::vector<std::vector<double>> readRows(const std::string& path, std::string_view separators) {
    std::ifstream file(path);
    if (!file) throw std::runtime_error(path + ": cannot open the reflectivity table");
    std::vector<std::vector<double>> rows;
    std::string line;
    std::size_t lineNumber = 0;
    while (std::getline(file, line)) {
        ++lineNumber;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        rows.push_back(parseLine(line, separators, path, lineNumber));
        if (rows.size() > 1 && rows.back().size() != rows.front().size()) {
            fail(path, lineNumber,
                 "expected " + std::to_string(rows.front().size()) + " values, found " +
                     std::to_string(rows.back().size()));
        }
    }
    if (rows.empty()) throw std::runtime_error(path + ": empty reflectivity table");
    return rows;
}

void checkRange(const std::string& path, const std::vector<std::vector<double>>& rows,
                double maximum) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
        for (double v : rows[r]) {
            if (v < 0.0 || v > maximum) {
                fail(path, r + 1,
                     "value " + std::to_string(v) + " outside 0.." + std::to_string(maximum));
            }
        }
    }
}

std::size_t wrapIndex(double position, std::size_t count) {
    const auto n = static_cast<long long>(count);
    long long i = static_cast<long long>(std::floor(position));
    i %= n;
    if (i < 0) i += n;
    return static_cast<std::size_t>(i);
}

}  // namespace

ReflectivityTable::ReflectivityTable(std::size_t latitudeCount, std::size_t longitudeCount,
                                     std::vector<double> values)
    : latitudeCount_(latitudeCount), longitudeCount_(longitudeCount), values_(std::move(values)) {
    if (values_.size() != latitudeCount_ * longitudeCount_) {
        throw std::logic_error("ReflectivityTable: size does not match its shape");
    }
}

double ReflectivityTable::sample(double latitude, double longitude) const {
    const double latStep = kPi / static_cast<double>(latitudeCount_);
    const double lonStep = 2.0 * kPi / static_cast<double>(longitudeCount_);
    const auto row = static_cast<std::size_t>(std::clamp(
        std::floor((latitude + kPi / 2) / latStep), 0.0, static_cast<double>(latitudeCount_ - 1)));
    return at(row, wrapIndex((longitude + kPi) / lonStep, longitudeCount_));
}

double ReflectivityTable::boxMean(double latitude0, double latitude1, double longitude0,
                                  double longitude1) const {
    const double latStep = kPi / static_cast<double>(latitudeCount_);
    const double lonStep = 2.0 * kPi / static_cast<double>(longitudeCount_);
    // Table cell centres inside the box: first and last indices (longitude unwrapped).
    const auto firstRow = static_cast<long long>(std::ceil((latitude0 + kPi / 2) / latStep - 0.5));
    const auto lastRow =
        static_cast<long long>(std::ceil((latitude1 + kPi / 2) / latStep - 0.5)) - 1;
    const auto firstColumn = static_cast<long long>(std::ceil((longitude0 + kPi) / lonStep - 0.5));
    const auto lastColumn =
        static_cast<long long>(std::ceil((longitude1 + kPi) / lonStep - 0.5)) - 1;
    double sum = 0.0;
    double weights = 0.0;
    for (long long r = std::max(0LL, firstRow);
         r <= std::min(lastRow, static_cast<long long>(latitudeCount_) - 1); ++r) {
        const double weight =
            std::cos(-kPi / 2 + (static_cast<double>(r) + 0.5) * latStep);  // cell area ~ cos
        for (long long c = firstColumn; c <= lastColumn; ++c) {
            sum += weight * at(static_cast<std::size_t>(r),
                               wrapIndex(static_cast<double>(c), longitudeCount_));
            weights += weight;
        }
    }
    if (weights > 0.0) return sum / weights;
    return sample(0.5 * (latitude0 + latitude1), 0.5 * (longitude0 + longitude1));
}

std::string defaultResourceDirectory() { return LEME_RESOURCE_DIR; }

ReflectivityTable loadTomsTable(const std::string& path, LongitudeOrder order) {
    const auto rows = readRows(path, " \t");
    checkRange(path, rows, 100.0);
    // Lines are longitude bands (in `order`), columns latitude bands from +90 deg south.
    const std::size_t longitudes = rows.size();
    const std::size_t latitudes = rows.front().size();
    std::vector<double> values(latitudes * longitudes);
    for (std::size_t lon = 0; lon < longitudes; ++lon) {
        for (std::size_t fromNorth = 0; fromNorth < latitudes; ++fromNorth) {
            const std::size_t lat = latitudes - 1 - fromNorth;
            const std::size_t line =
                order == LongitudeOrder::EastwardFrom180W ? lon : longitudes - 1 - lon;
            values[lat * longitudes + lon] = rows[line][fromNorth] / 100.0;
        }
    }
    return {latitudes, longitudes, std::move(values)};
}

ReflectivityTable loadCeresTable(const std::string& path) {
    const auto rows = readRows(path, ",");
    checkRange(path, rows, 1.0);
    // Lines are latitude bands from -90 deg north, columns longitude bands from -180 deg east.
    const std::size_t latitudes = rows.size();
    const std::size_t longitudes = rows.front().size();
    std::vector<double> values;
    values.reserve(latitudes * longitudes);
    for (const auto& row : rows) values.insert(values.end(), row.begin(), row.end());
    return {latitudes, longitudes, std::move(values)};
}

ReflectivityTable combineMeanAndDeviation(const ReflectivityTable& mean,
                                          const ReflectivityTable& deviation, double k) {
    if (mean.latitudeCount() != deviation.latitudeCount() ||
        mean.longitudeCount() != deviation.longitudeCount()) {
        throw std::runtime_error(
            "reflectivity: mean and standard deviation tables differ in shape");
    }
    std::vector<double> values;
    values.reserve(mean.latitudeCount() * mean.longitudeCount());
    for (std::size_t r = 0; r < mean.latitudeCount(); ++r) {
        for (std::size_t c = 0; c < mean.longitudeCount(); ++c) {
            values.push_back(std::clamp(mean.at(r, c) + k * deviation.at(r, c), 0.0, 1.0));
        }
    }
    return {mean.latitudeCount(), mean.longitudeCount(), std::move(values)};
}

}  // namespace leme::models
