#pragma once
// The kernel's and the models' log (SMP2 ILogger, thesis Fig 5.13): levels, a ring buffer the GUI
// reads from, an optional log file, and listeners. Thread-safe.

#include <chrono>
#include <cstdint>
#include <deque>
#include <fstream>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "kernel/sim_time.h"

namespace leme {

enum class LogLevel { Info, Warning, Error, Event, Debug };
const char* logLevelName(LogLevel level);

struct LogEntry {
    std::uint64_t sequence = 0;
    Nanoseconds simulationTime = 0;
    std::chrono::system_clock::time_point wallTime;
    LogLevel level = LogLevel::Info;
    std::string source;
    std::string message;
};

// "12.5 warning Source: message"
std::string formatLogEntry(const LogEntry& entry);

class Logger {
  public:
    using Listener = std::function<void(const LogEntry&)>;

    explicit Logger(std::size_t capacity = 10000);

    void setClock(std::function<Nanoseconds()> simulationClock);
    // Appends every entry to this file from now on. Returns false if it cannot be opened.
    bool openFile(const std::string& path);
    void addListener(Listener listener);

    void log(LogLevel level, const std::string& source, const std::string& message);
    void info(const std::string& source, const std::string& message) {
        log(LogLevel::Info, source, message);
    }
    void warning(const std::string& source, const std::string& message) {
        log(LogLevel::Warning, source, message);
    }
    void error(const std::string& source, const std::string& message) {
        log(LogLevel::Error, source, message);
    }
    void event(const std::string& source, const std::string& message) {
        log(LogLevel::Event, source, message);
    }
    void debug(const std::string& source, const std::string& message) {
        log(LogLevel::Debug, source, message);
    }

    // Entries still in the ring with a sequence number above `after`.
    std::vector<LogEntry> entriesAfter(std::uint64_t after) const;
    std::size_t capacity() const { return capacity_; }

  private:
    mutable std::mutex mutex_;
    std::size_t capacity_;
    std::deque<LogEntry> ring_;
    std::uint64_t nextSequence_ = 1;
    std::function<Nanoseconds()> clock_;
    std::ofstream file_;
    std::vector<Listener> listeners_;
};

}  // namespace leme
