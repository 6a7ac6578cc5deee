#include "models/obc/mlp_weights.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace leme::models {

namespace {

[[noreturn]] void fail(const std::string& path, int line, const std::string& why) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + why);
}

}  // namespace

// The format: '#' comments, then for W1, b1, W2, b2 in this order a line "NAME ROWS COLS"
// followed by ROWS lines of COLS numbers; the biases are one row (1 x N).
MlpWeights readMlpWeights(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot read the MLP weights");
    int lineNumber = 0;
    auto nextLine = [&](std::string& line) {
        while (std::getline(in, line)) {
            ++lineNumber;
            if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
            if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
        }
        return false;
    };
    auto readMatrix = [&](const std::string& name) {
        std::string line;
        if (!nextLine(line)) fail(path, lineNumber, "missing " + name);
        std::istringstream head(line);
        std::string word;
        long rows = 0;
        long cols = 0;
        head >> word >> rows >> cols;
        if (word != name || rows <= 0 || cols <= 0 || rows > 10000 || cols > 10000) {
            fail(path, lineNumber, "expected \"" + name + " ROWS COLS\"");
        }
        Eigen::MatrixXd m(rows, cols);
        for (long r = 0; r < rows; ++r) {
            if (!nextLine(line))
                fail(path, lineNumber, name + ": missing row " + std::to_string(r));
            std::istringstream values(line);
            for (long c = 0; c < cols; ++c) {
                if (!(values >> m(r, c))) {
                    fail(path, lineNumber,
                         name + ": row " + std::to_string(r) + " needs " + std::to_string(cols) +
                             " numbers");
                }
            }
            if (values >> word)
                fail(path, lineNumber, name + ": more than " + std::to_string(cols) + " numbers");
        }
        return m;
    };
    MlpWeights w;
    w.w1 = readMatrix("W1");
    const Eigen::MatrixXd b1 = readMatrix("b1");
    w.w2 = readMatrix("W2");
    const Eigen::MatrixXd b2 = readMatrix("b2");
    if (b1.rows() != 1 || b1.cols() != w.w1.rows() || w.w2.cols() != w.w1.rows() ||
        b2.rows() != 1 || b2.cols() != w.w2.rows()) {
        fail(path, lineNumber, "the sizes do not chain: W1 h x n, b1 1 x h, W2 m x h, b2 1 x m");
    }
    w.b1 = b1.row(0).transpose();
    w.b2 = b2.row(0).transpose();
    return w;
}

}  // namespace leme::models
