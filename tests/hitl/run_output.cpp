#include "tests/hitl/run_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace leme::testing {

Csv readCsv(const std::string& path) {
    Csv csv;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::stringstream header(line);
    std::string name;
    for (std::size_t i = 0; std::getline(header, name, ','); ++i) csv.column[name] = i;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
        csv.rows.push_back(row);
    }
    return csv;
}

double finalValue(const std::string& output, const std::string& path) {
    const auto at = output.find(path + " = ");
    if (at == std::string::npos) return NAN;
    return std::stod(output.substr(at + path.size() + 3));
}

std::string tempPath(const std::string& name) {
    return ::testing::TempDir() + "leme_hitl_" + std::to_string(::getpid()) + "_" + name;
}

bool vectorChanged(const Csv& csv, const std::string& path, std::size_t i) {
    for (const char* axis : {"[0]", "[1]", "[2]"}) {
        if (csv.at(i, path + axis) != csv.at(i - 1, path + axis)) return true;
    }
    return false;
}

}  // namespace leme::testing
