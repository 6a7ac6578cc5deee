#pragma once
// Controller: the on-board PD attitude controller with its four modes (thesis 6.1.4), wrapping
// flight/attitude_control.h. Its torque drives SCDynamics.SCDyn_U_Torque_B (or the wheels).

#include <Eigen/Geometry>
#include <cstdint>

#include "kernel/model.h"

namespace leme::models {

class Controller : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override { mode_ = modeParameter_; }
    void step();  // entry point "Step"

  private:
    // Inputs
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};                     // Ctrl_U_SunVector_B
    bool sunValid_ = false;                                        // Ctrl_U_SunValid
    Eigen::Quaterniond attitude_{Eigen::Quaterniond::Identity()};  // Ctrl_U_Attitude_J
    bool attitudeValid_ = false;                                   // Ctrl_U_AttitudeValid
    Eigen::Vector3d rate_{0.0, 0.0, 0.0};                          // Ctrl_U_Rate_B, rad/s
    bool rateValid_ = false;                                       // Ctrl_U_RateValid
    Eigen::Vector3d position_{0.0, 0.0, 0.0};                      // Ctrl_U_Position_J, m
    Eigen::Vector3d velocity_{0.0, 0.0, 0.0};                      // Ctrl_U_Velocity_J, m/s
    bool navigationValid_ = false;                                 // Ctrl_U_NavigationValid
    // Parameters
    std::int32_t modeParameter_ = 0;  // Ctrl_P_Mode
    double kp_ = 100.0;               // Ctrl_P_Kp, N m/rad
    double kd_ = 400.0;               // Ctrl_P_Kd, N m s/rad
    double torqueLimit_ = 0.0;        // Ctrl_P_TorqueLimit, N m, 0 = unlimited
    Eigen::Quaterniond target_{Eigen::Quaterniond::Identity()};  // Ctrl_P_TargetQuaternion
    // Outputs
    std::int32_t mode_ = 0;                  // Ctrl_Y_Mode
    Eigen::Vector3d torque_{0.0, 0.0, 0.0};  // Ctrl_Y_Torque_B, N m
    Eigen::Vector3d error_{0.0, 0.0, 0.0};   // Ctrl_Y_AttitudeError_B, rad
    double pointingError_ = 0.0;             // Ctrl_Y_PointingError, rad
    bool active_ = false;                    // Ctrl_Y_Active
};

}  // namespace leme::models
