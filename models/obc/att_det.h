#pragma once
// AttDet: attitude determination in the mode the FDIR commands (thesis 6.4.1, Fig 6.15): star
// tracker, TRIAD from the magnetometer and the determined Sun, or gyro propagation of the last
// valid quaternion AttDet_Y_Qinit (flight/attitude_determination.h).

#include <Eigen/Geometry>
#include <cstdint>

#include "kernel/model.h"
#include "kernel/sim_time.h"

namespace leme::models {

class AttDet : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override {
        writer.write(lastTime_);
        writer.write(hasRun_);
    }
    void restore(StateReader& reader) override {
        reader.read(lastTime_);
        reader.read(hasRun_);
    }
    void step();  // entry point "Step"

  private:
    // Inputs
    std::int32_t modeCommand_ = 1;                                    // AttDet_U_ModeCommand
    Eigen::Quaterniond strAttitude_{Eigen::Quaterniond::Identity()};  // AttDet_U_StrAttitude_J
    bool strValid_ = false;                                           // AttDet_U_StrValid
    Eigen::Vector3d magField_{0.0, 0.0, 0.0};                         // AttDet_U_MagField_B, T
    bool magValid_ = false;                                           // AttDet_U_MagValid
    Eigen::Vector3d magReference_{0.0, 0.0, 0.0};                     // AttDet_U_MagReference_J, T
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};                        // AttDet_U_SunVector_B
    bool sunValid_ = false;                                           // AttDet_U_SunValid
    Eigen::Vector3d sunReference_{1.0, 0.0, 0.0};                     // AttDet_U_SunReference_J
    Eigen::Vector3d rate_{0.0, 0.0, 0.0};                             // AttDet_U_Rate_B, rad/s
    bool rateValid_ = false;                                          // AttDet_U_RateValid
    // Parameters
    double minTriadAngle_ = 0.0872664625997165;  // AttDet_P_MinTriadAngle, rad (5 deg)
    // Outputs
    std::int32_t mode_ = 0;                                        // AttDet_Y_Mode
    Eigen::Quaterniond attitude_{Eigen::Quaterniond::Identity()};  // AttDet_Y_Attitude_J
    bool valid_ = false;                                           // AttDet_Y_Valid
    Eigen::Quaterniond qinit_{0.0, 0.0, 0.0, 0.0};                 // AttDet_Y_Qinit, state

    Nanoseconds lastTime_ = 0;
    bool hasRun_ = false;
};

}  // namespace leme::models
