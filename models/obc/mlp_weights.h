#pragma once
// The weights of a one-hidden-layer perceptron, as tools/mlp/train_sun_mlp.py writes them
// (resources/mlp/README.md): y = W2 tanh(W1 x + b1) + b2. Read by the native SunDetMLP and, in
// numpy, by scenarios/algorithm-experiment/sun_det_mlp.py, so both run the same network.

#include <Eigen/Core>
#include <string>

namespace leme::models {

struct MlpWeights {
    Eigen::MatrixXd w1;  // hidden x inputs
    Eigen::VectorXd b1;  // hidden
    Eigen::MatrixXd w2;  // outputs x hidden
    Eigen::VectorXd b2;  // outputs

    Eigen::VectorXd evaluate(const Eigen::VectorXd& x) const {
        return w2 * (w1 * x + b1).array().tanh().matrix() + b2;
    }
};

// Reads a weights file; throws std::runtime_error("file:line: why") on a bad one.
MlpWeights readMlpWeights(const std::string& path);

}  // namespace leme::models
