#include "kernel/logger.h"

namespace leme {

const char* logLevelName(LogLevel level) {
    switch (level) {
        case LogLevel::Info:
            return "info";
        case LogLevel::Warning:
            return "warning";
        case LogLevel::Error:
            return "error";
        case LogLevel::Event:
            return "event";
        case LogLevel::Debug:
            return "debug";
    }
    return "info";
}

std::string formatLogEntry(const LogEntry& entry) {
    return formatSeconds(entry.simulationTime) + " " + logLevelName(entry.level) + " " +
           entry.source + ": " + entry.message;
}

Logger::Logger(std::size_t capacity) : capacity_(capacity) {}

void Logger::setClock(std::function<Nanoseconds()> simulationClock) {
    std::lock_guard lock(mutex_);
    clock_ = std::move(simulationClock);
}

bool Logger::openFile(const std::string& path) {
    std::lock_guard lock(mutex_);
    file_.open(path, std::ios::app);
    return file_.is_open();
}

void Logger::addListener(Listener listener) {
    std::lock_guard lock(mutex_);
    listeners_.push_back(std::move(listener));
}

void Logger::log(LogLevel level, const std::string& source, const std::string& message) {
    std::vector<Listener> listeners;
    LogEntry entry;
    {
        std::lock_guard lock(mutex_);
        entry.sequence = nextSequence_++;
        entry.simulationTime = clock_ ? clock_() : 0;
        entry.wallTime = std::chrono::system_clock::now();
        entry.level = level;
        entry.source = source;
        entry.message = message;
        ring_.push_back(entry);
        if (ring_.size() > capacity_) ring_.pop_front();
        if (file_.is_open()) file_ << formatLogEntry(entry) << '\n' << std::flush;
        listeners = listeners_;
    }
    // Outside the lock, so a listener may log or read the ring.
    for (const auto& listener : listeners) listener(entry);
}

std::vector<LogEntry> Logger::entriesAfter(std::uint64_t after) const {
    std::lock_guard lock(mutex_);
    std::vector<LogEntry> out;
    for (const auto& e : ring_) {
        if (e.sequence > after) out.push_back(e);
    }
    return out;
}

}  // namespace leme
