#pragma once
// Reading what a leme-cli run left behind: its --record CSV and its --print-final lines.

#include <map>
#include <string>
#include <vector>

namespace leme::testing {

struct Csv {
    std::map<std::string, std::size_t> column;
    std::vector<std::vector<double>> rows;
    double at(std::size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
};

Csv readCsv(const std::string& path);
// The number after "PATH = " in a run's output; NaN when absent.
double finalValue(const std::string& output, const std::string& path);
// A file name in the test's temporary directory, unique to this process.
std::string tempPath(const std::string& name);
// Any element of the vector field PATH differs between rows i-1 and i.
bool vectorChanged(const Csv& csv, const std::string& path, std::size_t i);

}  // namespace leme::testing
