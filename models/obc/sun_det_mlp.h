#pragma once
// SunDetMLP: the Sun determination of thesis 6.10 by a multilayer perceptron (one hidden layer
// of tanh units, trained by tools/mlp/train_sun_mlp.py on a day of nadir pointing): the CSS
// currents over the maximum current in, the Sun direction out, normalised. Good where it was
// trained, far off elsewhere, as the thesis found (Table 6.8).

#include <Eigen/Core>
#include <array>

#include "kernel/field_string.h"
#include "kernel/model.h"
#include "models/obc/mlp_weights.h"

namespace leme::models {

class SunDetMLP : public Model {
  public:
    static constexpr std::size_t kSensorCount = 8;

    using Model::Model;

    void publish(Publisher& publisher) override;
    void configure() override;  // reads the weights
    void step();                // entry point "Step"

  private:
    std::array<double, kSensorCount> currents_{};     // SunMLP_U_Currents, mA
    FieldString weightsFile_{"mlp/sun_det_mlp.txt"};  // SunMLP_P_Weights (in resources/)
    double maxCurrent_ = 1.0;                         // SunMLP_P_MaxCurrent, mA
    double currentThreshold_ = 1e-3;                  // SunMLP_P_CurrentThreshold, mA
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};        // SunMLP_Y_SunVector_B, state
    bool valid_ = false;                              // SunMLP_Y_Valid
    MlpWeights weights_;
};

}  // namespace leme::models
