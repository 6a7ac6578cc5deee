#pragma once
// The serial side of the ObcIF model: a thread of its own that owns the port, writes the sensor
// frames the simulation queues, parses the bytes that come back and queues the command frames.
// The simulation thread only moves frames in and out of bounded queues under a short lock, never
// waits for the device. The thread reopens the port by itself when it fails or disappears.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "kernel/logger.h"
#include "models/hitl/serial_port.h"
#include "models/obc/link/obc_frame.h"
#include "models/obc/link/obc_parser.h"

namespace leme::models {

class SerialLink {
  public:
    static constexpr std::size_t kOutgoingCapacity = 8;   // sensor frames waiting to be written
    static constexpr std::size_t kIncomingCapacity = 16;  // command frames waiting for a step

    struct Received {
        obc_frame frame;
        double roundTrip = -1.0;  // s from writing the answered sensor frame; < 0 unknown
    };
    struct Stats {
        std::uint64_t framesSent = 0;
        std::uint64_t framesReceived = 0;
        std::uint64_t badFrames = 0;
        std::uint64_t garbageBytes = 0;
        std::uint64_t droppedOutgoing = 0;  // the queue was full: the device is slower than us
        std::uint64_t connections = 0;      // successful opens
    };
    struct LogLine {
        LogLevel level;
        std::string message;
    };

    SerialLink() = default;
    ~SerialLink() { stop(); }
    SerialLink(const SerialLink&) = delete;
    SerialLink& operator=(const SerialLink&) = delete;

    void start();
    void stop();
    // New settings, or enabled = false to close; the thread applies them on its next turn.
    void configure(const SerialSettings& settings, bool enabled);
    bool isOpen() const { return open_.load(); }

    // Simulation thread: queue one encoded sensor frame (the oldest is dropped when full).
    void send(std::vector<std::uint8_t> bytes, std::uint16_t sequence);
    void drain(std::vector<Received>& frames);
    void drainLog(std::vector<LogLine>& lines);
    Stats stats() const;

  private:
    void run();
    void log(LogLevel level, std::string message);
    void closePort(const std::string& why);

    using Clock = std::chrono::steady_clock;
    mutable std::mutex mutex_;
    SerialSettings settings_;
    bool enabled_ = false;
    std::uint64_t generation_ = 0;  // bumped by configure
    std::deque<std::pair<std::vector<std::uint8_t>, std::uint16_t>> outgoing_;
    std::deque<Received> incoming_;
    std::vector<LogLine> log_;
    Stats stats_;

    // Thread-owned.
    SerialPort port_;
    obc_parser parser_{};
    Clock::time_point sentAt_[256]{};  // by sensor sequence number & 255
    std::string lastOpenError_;
    bool flapping_ = false;  // opened and hung up at once: retried quietly until bytes come
    std::chrono::steady_clock::time_point connectedAt_;

    std::atomic<bool> open_{false};
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace leme::models
