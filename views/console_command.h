#pragma once
// Reads one console line as a journal command without its time column
// ("force Eclipse.Eclipse_Y_Status true", "unforce Spring.Osc_P_Mass", "trigger Ticks.Step"),
// with the journal's rules: '#' starts a comment, set/force need a value, the others take none.

#include <optional>
#include <string>

#include "kernel/steering_command.h"

namespace leme::views {

struct ConsoleParse {
    std::optional<SteeringCommand> command;  // empty on error or on a blank line
    std::string error;                       // "column N: ..." when the line is wrong
};

ConsoleParse parseConsoleCommand(const std::string& line);

}  // namespace leme::views
