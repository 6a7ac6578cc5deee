#pragma once
// ObcIF: the simulator's side of the on-board computer in the loop (thesis 6.1.4, Fig 6.6). In
// the HITL assembly it takes the place of the on-board models: each step it sends the sensor data
// the OBC needs in a sensor frame (docs/obc-protocol.md), in nominal mode a navigation frame too,
// and publishes the last commands the OBC sent back (torque, solar array angle) to the plant. The
// serial I/O runs in SerialLink's thread.
//
// Time: the OBC keeps its own clock; the link timeout is counted in simulation time, so a run
// accelerated together with the OBC's cycle (leme-obc --cycle) keeps its meaning.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "kernel/model.h"
#include "kernel/sim_time.h"
#include "models/hitl/serial_link.h"

namespace leme::models {

class ObcIF : public Model {
  public:
    static constexpr std::size_t kSensorCount = 8;

    using Model::Model;
    ~ObcIF() override { link_.stop(); }

    void publish(Publisher& publisher) override;
    void initialise() override;
    void step();  // entry point "Step"

  private:
    SerialSettings currentSettings() const;
    void applySettings();
    void takeCommands(Nanoseconds now);
    void sendSensors(Nanoseconds now);
    void sendNavigation(Nanoseconds now);
    void publishStats();
    std::string portRefusal() const;

    // Inputs
    std::array<double, kSensorCount> currents_{};                  // ObcIF_U_Currents, mA
    Eigen::Vector3d rate_{0.0, 0.0, 0.0};                          // ObcIF_U_Rate_B, rad/s
    bool rateValid_ = false;                                       // ObcIF_U_RateValid
    Eigen::Quaterniond attitude_{Eigen::Quaterniond::Identity()};  // ObcIF_U_Attitude_J
    bool attitudeValid_ = false;                                   // ObcIF_U_AttitudeValid
    Eigen::Vector3d position_{0.0, 0.0, 0.0};                      // ObcIF_U_Position_J, m
    Eigen::Vector3d velocity_{0.0, 0.0, 0.0};                      // ObcIF_U_Velocity_J, m/s
    bool navigationValid_ = false;                                 // ObcIF_U_NavigationValid
    // Parameters
    FieldString device_;          // ObcIF_P_Device
    std::int32_t baud_ = 115200;  // ObcIF_P_Baud
    std::int32_t parity_ = 0;     // ObcIF_P_Parity
    std::int32_t flow_ = 0;       // ObcIF_P_FlowControl
    bool connect_ = true;         // ObcIF_P_Connect
    double timeout_ = 5.0;        // ObcIF_P_Timeout, s of simulation time
    std::int32_t mode_ = 0;       // ObcIF_P_Mode
    // Outputs
    Eigen::Vector3d torque_{0.0, 0.0, 0.0};  // ObcIF_Y_Torque_B, N m
    double arrayAngle_ = 0.0;                // ObcIF_Y_ArrayAngle, rad
    double pointingError_ = 0.0;             // ObcIF_Y_PointingError, rad (the OBC's own)
    bool sunValid_ = false;                  // ObcIF_Y_SunValid
    bool linkFault_ = false;                 // ObcIF_Y_LinkFault
    bool connected_ = false;                 // ObcIF_Y_Connected
    double roundTrip_ = 0.0;                 // ObcIF_Y_RoundTrip, s
    double commandAge_ = 0.0;                // ObcIF_Y_CommandAge, s since the last commands
    std::int64_t obcCycle_ = 0;              // ObcIF_Y_ObcCycle
    std::int64_t framesSent_ = 0;            // ObcIF_Y_FramesSent
    std::int64_t framesReceived_ = 0;        // ObcIF_Y_FramesReceived
    std::int64_t badFrames_ = 0;             // ObcIF_Y_BadFrames
    std::int64_t garbageBytes_ = 0;          // ObcIF_Y_GarbageBytes
    std::int64_t droppedFrames_ = 0;         // ObcIF_Y_DroppedFrames
    FieldString lastSent_;                   // ObcIF_Y_LastSentHex
    FieldString lastReceived_;               // ObcIF_Y_LastReceivedHex

    SerialLink link_;
    SerialSettings applied_;
    bool appliedConnect_ = false;
    bool configured_ = false;
    std::uint16_t sequence_ = 0;
    Nanoseconds lastCommandTime_ = 0;
    std::vector<SerialLink::Received> received_;
    std::vector<SerialLink::LogLine> logLines_;
};

}  // namespace leme::models
