#pragma once
// FDIR: the on-board fault detection, isolation and recovery rules of thesis 6.4.1, checked at
// 1 Hz (flight/fdir.h): pointing error, solar-array orientation (the wing does not follow its
// command: a slew within the drive's rate is no error), Sun/beta coherence in nominal mode, and
// the equipment health that selects the attitude determination mode by the fault tree of
// Fig 6.14. Counters and flags are published, as the thesis plots them (Fig 6.19).

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/model.h"
#include "kernel/sim_time.h"

namespace leme::models {

class FdirMonitor : public Model {
  public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override { writer.write(lastCheck_); }
    void restore(StateReader& reader) override { reader.read(lastCheck_); }
    void step();  // entry point "Step"

  private:
    struct Rule {
        std::int32_t count = 0;
        bool fault = false;
    };
    void publishRule(Publisher& p, const std::string& name, Rule& rule, const std::string& what,
                     std::vector<std::string> checked);
    void selectAttDetMode();  // the fault tree on the effective faults

    // Inputs
    std::int32_t controllerMode_ = 0;                           // FDIR_U_ControllerMode
    bool controllerActive_ = false;                             // FDIR_U_ControllerActive
    double pointingError_ = 0.0;                                // FDIR_U_PointingError, rad
    double sagCommandedAngle_ = 0.0;                            // FDIR_U_SagCommandedAngle, rad
    double sag1Angle_ = 0.0;                                    // FDIR_U_SAG1Angle, rad
    double sag2Angle_ = 0.0;                                    // FDIR_U_SAG2Angle, rad
    Eigen::Vector3d sunVector_{1.0, 0.0, 0.0};                  // FDIR_U_SunVector_B
    bool sunValid_ = false;                                     // FDIR_U_SunValid
    bool strValid_ = true;                                      // FDIR_U_StrValid
    bool mgmValid_ = true;                                      // FDIR_U_MgmValid
    bool gyroValid_ = true;                                     // FDIR_U_GyroValid
    bool cssValid_ = true;                                      // FDIR_U_CssValid
    bool eclipse_ = false;                                      // FDIR_U_Eclipse
    Eigen::Quaterniond qinit_{Eigen::Quaterniond::Identity()};  // FDIR_U_Qinit
    // Parameters
    std::int32_t persistence_ = 10;                   // FDIR_P_Persistence
    double pointingErrorLimit_ = 0.0872664625997165;  // FDIR_P_PointingErrorLimit, rad (5 deg)
    double sagAngleLimit_ = 0.0872664625997165;       // FDIR_P_SagAngleLimit, rad (5 deg)
    double betaLimit_ = 0.5235987755982988;           // FDIR_P_BetaLimit, rad (30 deg)
    double sagRate_ = 0.0174532925199433;             // FDIR_P_SagRate, rad/s (1 deg/s)
    // Outputs (state: the counters are the FDIR's memory)
    Rule pointing_, sag1_, sag2_, beta_, str_, mgm_, gyro_, css_;
    double sag1Expected_ = 0.0;    // FDIR_Y_SAG1Expected, rad
    double sag2Expected_ = 0.0;    // FDIR_Y_SAG2Expected, rad
    double betaAngle_ = 0.0;       // FDIR_Y_BetaAngle, rad
    std::int32_t attDetMode_ = 1;  // FDIR_Y_AttDetMode
    bool attDetFault_ = false;     // FDIR_Y_AttDetFault

    Nanoseconds lastCheck_ = 0;  // the expected wing angles move for the time since
};

}  // namespace leme::models
