#include "models/hitl/serial_link.h"

namespace leme::models {

void SerialLink::start() {
    if (thread_.joinable()) return;
    stop_ = false;
    thread_ = std::thread([this] { run(); });
}

void SerialLink::stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
}

void SerialLink::configure(const SerialSettings& settings, bool enabled) {
    std::lock_guard lock(mutex_);
    settings_ = settings;
    enabled_ = enabled;
    ++generation_;
}

void SerialLink::send(std::vector<std::uint8_t> bytes, std::uint16_t sequence) {
    std::lock_guard lock(mutex_);
    if (outgoing_.size() >= kOutgoingCapacity) {
        outgoing_.pop_front();
        ++stats_.droppedOutgoing;
    }
    outgoing_.emplace_back(std::move(bytes), sequence);
}

void SerialLink::drain(std::vector<Received>& frames) {
    std::lock_guard lock(mutex_);
    frames.assign(incoming_.begin(), incoming_.end());
    incoming_.clear();
}

void SerialLink::drainLog(std::vector<LogLine>& lines) {
    std::lock_guard lock(mutex_);
    lines = std::move(log_);
    log_.clear();
}

SerialLink::Stats SerialLink::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

void SerialLink::log(LogLevel level, std::string message) {
    std::lock_guard lock(mutex_);
    log_.push_back({level, std::move(message)});
}

void SerialLink::closePort(const std::string& why) {
    if (!port_.isOpen()) return;
    port_.close();
    open_ = false;
    if (!why.empty()) log(LogLevel::Error, why);
}

void SerialLink::run() {
    std::uint64_t appliedGeneration = 0;
    SerialSettings settings;
    bool enabled = false;
    Clock::time_point lastByte = Clock::now();
    std::vector<std::pair<std::vector<std::uint8_t>, std::uint16_t>> toWrite;
    while (!stop_) {
        bool reconfigured = false;
        {
            std::lock_guard lock(mutex_);
            if (generation_ != appliedGeneration) {
                appliedGeneration = generation_;
                reconfigured = true;
                enabled = enabled_;
            }
        }
        if (reconfigured) {
            // Closed outside the lock: closing a USB port can take a while, and the simulation
            // thread takes that lock every step.
            if (port_.isOpen()) {
                port_.close();
                open_ = false;
                log(LogLevel::Info, "closed " + settings.device);
            }
            std::lock_guard lock(mutex_);
            settings = settings_;
            lastOpenError_.clear();
        }
        if (!enabled || settings.device.empty()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            continue;
        }
        if (!port_.isOpen()) {
            std::string error;
            if (!port_.open(settings, error)) {
                if (error != lastOpenError_) log(LogLevel::Warning, error + "; retrying");
                lastOpenError_ = error;
                std::this_thread::sleep_for(std::chrono::milliseconds(200));
                continue;
            }
            lastOpenError_.clear();
            parser_.size = 0;  // counters stay: the statistics are for the whole run
            open_ = true;
            connectedAt_ = Clock::now();
            {
                std::lock_guard lock(mutex_);
                if (!flapping_) ++stats_.connections;
                outgoing_.clear();  // samples queued while closed are stale
            }
            if (!flapping_) {
                log(LogLevel::Info, "connected to " + settings.device + " at " +
                                        std::to_string(settings.baud) + " bit/s");
            }
        }

        {
            std::lock_guard lock(mutex_);
            toWrite.assign(std::make_move_iterator(outgoing_.begin()),
                           std::make_move_iterator(outgoing_.end()));
            outgoing_.clear();
        }
        for (const auto& [bytes, sequence] : toWrite) {
            sentAt_[sequence & 0xFFU] = Clock::now();
            if (!port_.write(bytes.data(), bytes.size(), 200)) {
                closePort("write to " + settings.device + " failed; reconnecting");
                break;
            }
            std::lock_guard lock(mutex_);
            ++stats_.framesSent;
        }
        if (!port_.isOpen()) continue;

        std::uint8_t buffer[256];
        const long n = port_.read(buffer, sizeof buffer, 5);
        if (n < 0) {
            // A pseudo-terminal without its other end opens and hangs up at once, over and over:
            // say so once, then retry quietly (and slower) until bytes flow.
            const bool atOnce = Clock::now() - connectedAt_ < std::chrono::seconds(1);
            closePort(flapping_ ? std::string()
                      : atOnce  ? settings.device + " hangs up (no peer yet); retrying"
                                : settings.device + " is gone; reconnecting");
            flapping_ = flapping_ || atOnce;
            std::this_thread::sleep_for(std::chrono::milliseconds(flapping_ ? 500 : 100));
            continue;
        }
        const auto now = Clock::now();
        if (n > 0 && flapping_) {
            flapping_ = false;
            {
                std::lock_guard lock(mutex_);
                ++stats_.connections;
            }
            log(LogLevel::Info, "connected to " + settings.device + ": the peer answers");
        }
        if (n == 0) {
            // 50 ms of silence (a frame takes 6 ms at 115 200 bit/s): a partial frame is dead.
            if (now - lastByte > std::chrono::milliseconds(50)) obc_parser_idle(&parser_);
        } else {
            lastByte = now;
        }
        std::size_t at = 0;
        std::vector<Received> got;
        do {
            at += obc_parser_feed(&parser_, buffer + at, static_cast<std::size_t>(n) - at);
            obc_frame frame;
            while (obc_parser_next(&parser_, &frame)) {
                if (frame.type != OBC_FRAME_COMMANDS || frame.count != OBC_CMD_COUNT) continue;
                Received r{frame, -1.0};
                const auto answered =
                    static_cast<std::uint32_t>(frame.values[OBC_CMD_ANSWERED_SEQ]);
                const auto sent = sentAt_[answered & 0xFFU];
                if (sent != Clock::time_point{}) {
                    r.roundTrip = std::chrono::duration<double>(now - sent).count();
                }
                got.push_back(r);
            }
        } while (at < static_cast<std::size_t>(n));
        std::lock_guard lock(mutex_);
        for (const Received& r : got) {
            if (incoming_.size() >= kIncomingCapacity) incoming_.pop_front();
            incoming_.push_back(r);
        }
        stats_.framesReceived = parser_.stats.frames;
        stats_.badFrames = obc_parser_bad_frames(&parser_.stats);
        stats_.garbageBytes = parser_.stats.garbage_bytes;
    }
    port_.close();
    open_ = false;
}

}  // namespace leme::models
