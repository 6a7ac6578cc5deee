#include "models/hitl/obc_if.h"

#include <cmath>

#include "kernel/logger.h"
#include "kernel/time_keeper.h"
#include "models/obc/link/obc_frame.h"

namespace leme::models {

namespace {

const std::vector<std::string> kParityNames = {"None", "Odd", "Even"};
const std::vector<std::string> kFlowNames = {"None", "RtsCts", "XonXoff"};
// The OBC flies Sun pointing on its sensors alone; nominal (nadir, thesis 6.8) also on the
// attitude and the orbit of the navigation frame. Numbered as the flight core's ctrl_mode.
const std::vector<std::string> kModeNames = {"Standby", "SunPointing", "Nominal"};
constexpr std::int32_t kNominalMode = 2;

std::string hex(const std::uint8_t* bytes, std::size_t size) {
    static const char* kDigits = "0123456789ABCDEF";
    std::string text;
    for (std::size_t i = 0; i < size && text.size() + 2 <= FieldString::kMaxLength; ++i) {
        text += kDigits[bytes[i] >> 4];
        text += kDigits[bytes[i] & 0xF];
    }
    return text;
}

}  // namespace

std::string ObcIF::portRefusal() const {
    return link_.isOpen() ? "the serial port is open; set ObcIF.ObcIF_P_Connect = false first" : "";
}

void ObcIF::publish(Publisher& p) {
    p.array("ObcIF_U_Currents", currents_,
            {.unit = "mA",
             .description = "CSS1..CSS8 currents sent to the OBC (CSSAsbShadow.CSS_Y_Currents)",
             .kind = FieldKind::Input});
    p.field("ObcIF_U_Rate_B", rate_,
            {.unit = "rad/s",
             .description = "measured body rate sent to the OBC (Gyro.Gyro_Y_Rate_B)",
             .kind = FieldKind::Input});
    p.field("ObcIF_U_RateValid", rateValid_,
            {.description = "the rate is usable (Gyro.Gyro_Y_Valid)", .kind = FieldKind::Input});
    p.field("ObcIF_U_Attitude_J", attitude_,
            {.description = "attitude x,y,z,w, body relative to J2000, sent to the OBC in nominal "
                            "mode (STR.STR_Y_Attitude_J)",
             .kind = FieldKind::Input});
    p.field("ObcIF_U_AttitudeValid", attitudeValid_,
            {.description = "the attitude is usable (STR.STR_Y_Valid)", .kind = FieldKind::Input});
    p.field(
        "ObcIF_U_Position_J", position_,
        {.unit = "m",
         .description = "navigation position, J2000, sent in nominal mode (GPS.GPS_Y_Position_J)",
         .kind = FieldKind::Input});
    p.field(
        "ObcIF_U_Velocity_J", velocity_,
        {.unit = "m/s",
         .description = "navigation velocity, J2000, sent in nominal mode (GPS.GPS_Y_Velocity_J)",
         .kind = FieldKind::Input});
    p.field("ObcIF_U_NavigationValid", navigationValid_,
            {.description = "the navigation fix is usable (GPS.GPS_Y_Valid)",
             .kind = FieldKind::Input});
    auto refusal = [this] { return portRefusal(); };
    p.field("ObcIF_P_Device", device_,
            {.description = "serial device of the OBC (/dev/ttyACM0, a pseudo-terminal); empty: "
                            "no link. Changes only while disconnected",
             .kind = FieldKind::Parameter,
             .refusal = refusal});
    p.field("ObcIF_P_Baud", baud_,
            {.unit = "bit/s",
             .description = "serial rate (the thesis's LaunchPad: 115200)",
             .kind = FieldKind::Parameter,
             .min = 300,
             .max = 4000000,
             .refusal = refusal});
    p.enumeration("ObcIF_P_Parity", parity_,
                  {.description = "serial parity (8 data bits, 1 stop bit)",
                   .kind = FieldKind::Parameter,
                   .enumNames = kParityNames,
                   .refusal = refusal});
    p.enumeration("ObcIF_P_FlowControl", flow_,
                  {.description = "serial flow control",
                   .kind = FieldKind::Parameter,
                   .enumNames = kFlowNames,
                   .refusal = refusal});
    p.field("ObcIF_P_Connect", connect_,
            {.description = "open the device and keep reopening it; false closes it",
             .kind = FieldKind::Parameter});
    p.field("ObcIF_P_Timeout", timeout_,
            {.unit = "s",
             .description = "simulation time without a command frame before the link fault",
             .kind = FieldKind::Parameter,
             .min = 0.1});
    p.enumeration("ObcIF_P_Mode", mode_,
                  {.description = "controller mode commanded to the OBC in every sensor frame; "
                                  "Nominal also sends a navigation frame each step",
                   .kind = FieldKind::Parameter,
                   .enumNames = kModeNames});
    p.field("ObcIF_Y_Torque_B", torque_,
            {.unit = "N m",
             .description = "the last torque the OBC commanded, body frame (held on a fault)",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_ArrayAngle", arrayAngle_,
            {.unit = "rad",
             .description = "the last solar array angle the OBC commanded",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_PointingError", pointingError_,
            {.unit = "rad",
             .description = "the OBC's own pointing error (single precision)",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_SunValid", sunValid_,
            {.description = "the OBC's Sun determination was valid", .kind = FieldKind::Output});
    p.field("ObcIF_Y_LinkFault", linkFault_,
            {.description = "no command frame for ObcIF_P_Timeout: the commands are held",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_Connected", connected_,
            {.description = "the serial device is open", .kind = FieldKind::Output});
    p.field("ObcIF_Y_RoundTrip", roundTrip_,
            {.unit = "s",
             .description = "wall time from writing a sensor frame to reading the command frame "
                            "computed from it (includes the wait for the OBC's cycle)",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_CommandAge", commandAge_,
            {.unit = "s",
             .description = "simulation time since the last command frame",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_ObcCycle", obcCycle_,
            {.description = "the OBC's cycle counter in the last command frame",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_FramesSent", framesSent_,
            {.description = "sensor frames written", .kind = FieldKind::Output});
    p.field("ObcIF_Y_FramesReceived", framesReceived_,
            {.description = "valid frames read", .kind = FieldKind::Output});
    p.field("ObcIF_Y_BadFrames", badFrames_,
            {.description = "frames dropped: bad CRC, truncated, oversized, unknown type",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_GarbageBytes", garbageBytes_,
            {.description = "bytes read outside any frame", .kind = FieldKind::Output});
    p.field("ObcIF_Y_DroppedFrames", droppedFrames_,
            {.description = "sensor frames dropped because the device could not keep up",
             .kind = FieldKind::Output});
    p.field("ObcIF_Y_LastSentHex", lastSent_,
            {.description = "the last sensor frame, hexadecimal", .kind = FieldKind::Output});
    p.field("ObcIF_Y_LastReceivedHex", lastReceived_,
            {.description = "the last command frame, hexadecimal", .kind = FieldKind::Output});
    // What goes to the OBC, and what comes back: the OBC computes its commands from the sensor
    // frames, so they depend on them a cycle or more later.
    const std::vector<std::string> sensors = {
        "ObcIF_U_Currents",   "ObcIF_U_Rate_B",     "ObcIF_U_RateValid",
        "ObcIF_P_Mode",       "ObcIF_U_Attitude_J", "ObcIF_U_AttitudeValid",
        "ObcIF_U_Position_J", "ObcIF_U_Velocity_J", "ObcIF_U_NavigationValid"};
    const std::vector<std::string> port = {"ObcIF_P_Device", "ObcIF_P_Baud", "ObcIF_P_Parity",
                                           "ObcIF_P_FlowControl", "ObcIF_P_Connect"};
    std::vector<std::string> commands = sensors;
    commands.insert(commands.end(), port.begin(), port.end());
    p.dependsOn("ObcIF_Y_LastSentHex", sensors);
    for (const char* name : {"ObcIF_Y_Torque_B", "ObcIF_Y_ArrayAngle", "ObcIF_Y_PointingError",
                             "ObcIF_Y_SunValid", "ObcIF_Y_ObcCycle", "ObcIF_Y_LastReceivedHex"}) {
        p.dependsOn(name, commands);
    }
    for (const char* name : {"ObcIF_Y_Connected", "ObcIF_Y_RoundTrip", "ObcIF_Y_CommandAge",
                             "ObcIF_Y_FramesSent", "ObcIF_Y_FramesReceived", "ObcIF_Y_BadFrames",
                             "ObcIF_Y_GarbageBytes", "ObcIF_Y_DroppedFrames"}) {
        p.dependsOn(name, port);
    }
    p.dependsOn("ObcIF_Y_LinkFault",
                {"ObcIF_Y_CommandAge", "ObcIF_P_Timeout", "ObcIF_P_Connect", "ObcIF_P_Device"});
    p.entryPoint(
        "Step", [this] { step(); }, "exchange frames with the OBC and publish its commands");
}

void ObcIF::initialise() {
    lastCommandTime_ = time().simulationTime();
    link_.start();
}

SerialSettings ObcIF::currentSettings() const {
    return {device_.str(), baud_, static_cast<SerialParity>(parity_),
            static_cast<SerialFlow>(flow_)};
}

void ObcIF::applySettings() {
    const SerialSettings s = currentSettings();
    const bool changed = !configured_ || s.device != applied_.device || s.baud != applied_.baud ||
                         s.parity != applied_.parity || s.flow != applied_.flow ||
                         connect_ != appliedConnect_;
    if (!changed) return;
    link_.configure(s, connect_);
    applied_ = s;
    appliedConnect_ = connect_;
    configured_ = true;
    lastCommandTime_ = time().simulationTime();  // a new link gets its full timeout
    linkFault_ = false;
}

void ObcIF::takeCommands(Nanoseconds now) {
    link_.drain(received_);
    if (received_.empty()) return;
    const SerialLink::Received& last = received_.back();
    const float* v = last.frame.values;
    torque_ = {v[OBC_CMD_TORQUE_X], v[OBC_CMD_TORQUE_X + 1], v[OBC_CMD_TORQUE_X + 2]};
    arrayAngle_ = v[OBC_CMD_ARRAY_ANGLE];
    pointingError_ = v[OBC_CMD_POINTING_ERROR];
    sunValid_ = v[OBC_CMD_SUN_VALID] > 0.5F;
    obcCycle_ = static_cast<std::int64_t>(v[OBC_CMD_CYCLE]);
    if (last.roundTrip >= 0) roundTrip_ = last.roundTrip;
    std::uint8_t bytes[OBC_FRAME_MAX];
    const std::size_t size = obc_frame_encode(&last.frame, bytes, sizeof bytes);
    lastReceived_.assign(hex(bytes, size));
    lastCommandTime_ = now;
    if (linkFault_) {
        linkFault_ = false;
        logger().info(path(), "OBC link restored: commands again from " + applied_.device);
    }
}

// Sent before the sensor frame, so the OBC has this step's references when the sensors arrive.
void ObcIF::sendNavigation(Nanoseconds now) {
    obc_frame f{};
    f.type = OBC_FRAME_NAVIGATION;
    f.sequence = sequence_++;
    f.time_ns = static_cast<std::uint64_t>(now);
    f.count = OBC_NAV_COUNT;
    f.values[OBC_NAV_ATTITUDE_VALID] = attitudeValid_ ? 1.0F : 0.0F;
    const Eigen::Vector4d q = attitude_.coeffs();  // x, y, z, w
    for (int i = 0; i < 4; ++i) f.values[OBC_NAV_ATTITUDE_X + i] = static_cast<float>(q[i]);
    f.values[OBC_NAV_POSITION_VALID] = navigationValid_ ? 1.0F : 0.0F;
    for (int i = 0; i < 3; ++i) {
        f.values[OBC_NAV_POSITION_X + i] = static_cast<float>(position_[i]);
        f.values[OBC_NAV_VELOCITY_X + i] = static_cast<float>(velocity_[i]);
    }
    std::vector<std::uint8_t> bytes(OBC_FRAME_MAX);
    bytes.resize(obc_frame_encode(&f, bytes.data(), bytes.size()));
    if (link_.isOpen()) link_.send(std::move(bytes), f.sequence);
}

void ObcIF::sendSensors(Nanoseconds now) {
    obc_frame f{};
    f.type = OBC_FRAME_SENSORS;
    f.sequence = sequence_++;
    f.time_ns = static_cast<std::uint64_t>(now);
    f.count = OBC_SENS_COUNT;
    f.values[OBC_SENS_MODE] = static_cast<float>(mode_);
    f.values[OBC_SENS_RATE_VALID] = rateValid_ ? 1.0F : 0.0F;
    for (int i = 0; i < 3; ++i) f.values[OBC_SENS_RATE_X + i] = static_cast<float>(rate_[i]);
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        f.values[OBC_SENS_CSS_0 + i] = static_cast<float>(currents_[i]);
    }
    std::vector<std::uint8_t> bytes(OBC_FRAME_MAX);
    bytes.resize(obc_frame_encode(&f, bytes.data(), bytes.size()));
    lastSent_.assign(hex(bytes.data(), bytes.size()));
    if (link_.isOpen()) link_.send(std::move(bytes), f.sequence);
}

void ObcIF::publishStats() {
    const SerialLink::Stats s = link_.stats();
    framesSent_ = static_cast<std::int64_t>(s.framesSent);
    framesReceived_ = static_cast<std::int64_t>(s.framesReceived);
    badFrames_ = static_cast<std::int64_t>(s.badFrames);
    garbageBytes_ = static_cast<std::int64_t>(s.garbageBytes);
    droppedFrames_ = static_cast<std::int64_t>(s.droppedOutgoing);
    connected_ = link_.isOpen();
}

void ObcIF::step() {
    const Nanoseconds now = time().simulationTime();
    applySettings();
    link_.drainLog(logLines_);
    for (const auto& line : logLines_) logger().log(line.level, path(), line.message);
    takeCommands(now);
    if (mode_ == kNominalMode) sendNavigation(now);
    sendSensors(now);
    publishStats();
    // After a restore or a branch to an earlier time, the last command cannot be in the future.
    if (now < lastCommandTime_) lastCommandTime_ = now;
    commandAge_ = nanosecondsToSeconds(now - lastCommandTime_);
    if (connect_ && !device_.empty() && !linkFault_ && effective(commandAge_) > timeout_) {
        linkFault_ = true;
        logger().error(path(), "no command frame from the OBC on " + applied_.device + " for " +
                                   formatDouble(timeout_) +
                                   " s: link fault, holding the last commands");
    }
}

}  // namespace leme::models
