#pragma once
// SunDetSelect: which Sun determination the on-board software uses, chosen live (thesis 6.10:
// the least squares, the neural network, or a script). A `set SunSelect.SunSel_P_Algorithm MLP`
// is one journaled command; the consumers stay linked to this model's outputs.

#include <Eigen/Core>
#include <cstdint>

#include "kernel/model.h"

namespace leme::models {

class SunDetSelect : public Model {
  public:
    enum Algorithm : std::int32_t { LeastSquares = 0, MLP = 1, Python = 2 };

    using Model::Model;

    void publish(Publisher& publisher) override;
    void step();  // entry point "Step"

  private:
    std::int32_t algorithm_ = LeastSquares;        // SunSel_P_Algorithm
    Eigen::Vector3d leastSquares_{1.0, 0.0, 0.0};  // SunSel_U_LeastSquares_B
    bool leastSquaresValid_ = false;               // SunSel_U_LeastSquaresValid
    Eigen::Vector3d mlp_{1.0, 0.0, 0.0};           // SunSel_U_Mlp_B
    bool mlpValid_ = false;                        // SunSel_U_MlpValid
    Eigen::Vector3d python_{1.0, 0.0, 0.0};        // SunSel_U_Python_B
    bool pythonValid_ = false;                     // SunSel_U_PythonValid
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};     // SunSel_Y_SunVector_B
    bool valid_ = false;                           // SunSel_Y_Valid
};

}  // namespace leme::models
