#pragma once
// BaptaController: the solar array drive command (thesis 6.1.4), the wing angle about body Y that
// maximises the Sun's incidence, from the determined Sun (flight/bapta_control.h). Feeds
// SAG1/SAG2.SAG_U_CommandedAngle.

#include <Eigen/Core>

#include "kernel/model.h"

namespace leme::models {

class BaptaController : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void step();  // entry point "Step"

  private:
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};  // Bapta_U_SunVector_B
    bool sunValid_ = false;                     // Bapta_U_SunValid
    double commandedAngle_ = 0.0;               // Bapta_Y_CommandedAngle, rad, state
};

}  // namespace leme::models
