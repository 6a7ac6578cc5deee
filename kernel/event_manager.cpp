#include "kernel/event_manager.h"

#include "kernel/logger.h"

namespace leme {

void EventManager::subscribe(const std::string& event, Handler handler) {
    handlers_[event].push_back(std::move(handler));
}

void EventManager::emit(const std::string& event) {
    logger_.event("EventManager", event);
    auto it = handlers_.find(event);
    if (it == handlers_.end()) return;
    for (const auto& handler : it->second) handler(event);
}

}  // namespace leme
