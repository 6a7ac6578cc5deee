#pragma once
// The four times of SMP2's time keeper: simulation time (from 0), epoch time (the scenario's UTC
// epoch plus simulation time, also as TT), mission time (from a mission start), and wall time.
// Also the pace: as fast as possible, real time, or accelerated by a factor.

#include <chrono>
#include <string>

#include "kernel/calendar.h"
#include "kernel/sim_time.h"

namespace leme {

enum class SpeedMode { Afap, RealTime, Accelerated };

struct Speed {
    SpeedMode mode = SpeedMode::Afap;
    double factor = 1.0;  // simulated seconds per wall second; 1 in real time

    static constexpr double kMinFactor = 0.01;
    static constexpr double kMaxFactor = 1000.0;
};

// "afap", "realtime", "accelerated:FACTOR" (the leme-cli spelling).
std::string formatSpeed(const Speed& speed);
bool parseSpeed(const std::string& text, Speed& speed, std::string& error);

class TimeKeeper {
  public:
    Nanoseconds simulationTime() const { return simulationTime_; }
    void setSimulationTime(Nanoseconds t) { simulationTime_ = t; }

    void setEpoch(TaiNanoseconds epoch) { epoch_ = epoch; }
    TaiNanoseconds epoch() const { return epoch_; }
    TaiNanoseconds epochTime() const { return epoch_ + simulationTime_; }
    std::string epochTimeUtc() const { return formatUtc(epochTime()); }
    double julianDateTt() const { return leme::julianDateTt(epochTime()); }
    double julianDateUtc() const { return leme::julianDateUtc(epochTime()); }

    // Mission time runs from the mission start (the epoch unless the scenario says otherwise).
    void setMissionStart(TaiNanoseconds start) { missionStart_ = start; }
    Nanoseconds missionTime() const { return epochTime() - missionStart_; }

    static std::chrono::system_clock::time_point wallTime() {
        return std::chrono::system_clock::now();
    }

    const Speed& speed() const { return speed_; }
    void setSpeed(const Speed& speed) { speed_ = speed; }

  private:
    Nanoseconds simulationTime_ = 0;
    TaiNanoseconds epoch_ = 0;
    TaiNanoseconds missionStart_ = 0;
    Speed speed_;
};

}  // namespace leme
