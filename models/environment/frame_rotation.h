#pragma once
// FrameRotation: a J2000 vector expressed in the body frame, v_B = q^-1 v_J q, for the attitude
// q of the body frame relative to J2000 (q turns body axes into J2000). A user vector can be
// injected (added in J2000) before the rotation, as the thesis's Albedo_J2BF does.

#include <Eigen/Geometry>

#include "kernel/model.h"

namespace leme::models {

class FrameRotation : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override { step(); }
    void step();  // entry point "Step"

  private:
    Eigen::Vector3d vector_{0.0, 0.0, 0.0};                        // FrameRot_U_Vector_J
    Eigen::Quaterniond attitude_{Eigen::Quaterniond::Identity()};  // FrameRot_U_Attitude_J
    Eigen::Vector3d injection_{0.0, 0.0, 0.0};                     // FrameRot_P_Injection_J
    Eigen::Vector3d rotated_{0.0, 0.0, 0.0};                       // FrameRot_Y_Vector_B
};

}  // namespace leme::models
