#pragma once
// Global events (SMP2 IEventManager): the simulator's state changes ("EnterExecuting",
// "LeaveStandby", ...) and any event a model declares. Handlers run on the simulation thread.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace leme {

class Logger;

namespace events {
inline constexpr const char* LeaveConnecting = "LeaveConnecting";
inline constexpr const char* EnterInitialising = "EnterInitialising";
inline constexpr const char* LeaveInitialising = "LeaveInitialising";
inline constexpr const char* EnterStandby = "EnterStandby";
inline constexpr const char* LeaveStandby = "LeaveStandby";
inline constexpr const char* EnterExecuting = "EnterExecuting";
inline constexpr const char* LeaveExecuting = "LeaveExecuting";
inline constexpr const char* EnterStoring = "EnterStoring";
inline constexpr const char* LeaveStoring = "LeaveStoring";
inline constexpr const char* EnterRestoring = "EnterRestoring";
inline constexpr const char* LeaveRestoring = "LeaveRestoring";
inline constexpr const char* EnterExiting = "EnterExiting";
}  // namespace events

class EventManager {
  public:
    using Handler = std::function<void(const std::string& event)>;

    explicit EventManager(Logger& logger) : logger_(logger) {}

    void subscribe(const std::string& event, Handler handler);
    // Logs the event (level "event") and calls its handlers in subscription order.
    void emit(const std::string& event);

  private:
    Logger& logger_;
    std::map<std::string, std::vector<Handler>> handlers_;
};

}  // namespace leme
