#pragma once
// Monitor: truth-based figures of merit the thesis's monitor client computed: the error of the
// on-board Sun determination, and how far body +X points from the true Sun.

#include <Eigen/Core>

#include "kernel/model.h"

namespace leme::models {

class Monitor : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override { step(); }
    void step();  // entry point "Step"

  private:
    Eigen::Vector3d determinedSun_{1.0, 0.0, 0.0};  // Mon_U_DeterminedSun_B, body frame
    Eigen::Vector3d trueSun_{1.0, 0.0, 0.0};        // Mon_U_TrueSun_B, body frame
    double sunDetError_ = 0.0;                      // Mon_Y_SunDetError, rad
    double sunPointingError_ = 0.0;                 // Mon_Y_SunPointingError, rad
};

}  // namespace leme::models
