#pragma once
// How a panel sends a steering command to the simulation without knowing who runs it: the answer
// (applied, or the kernel's refusal) comes back later on the GUI thread, so nothing ever waits.

#include <functional>

#include "kernel/result.h"
#include "kernel/steering_command.h"

namespace leme::views {

class CommandSender {
  public:
    using Answer = std::function<void(const Result&)>;

    virtual ~CommandSender() = default;
    virtual void send(const SteeringCommand& command, Answer answer) = 0;
};

}  // namespace leme::views
