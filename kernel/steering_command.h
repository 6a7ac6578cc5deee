#pragma once
// A steering command on a field or an entry point: what the journal records and replays, and what
// the GUI, leme-cli --set/--force and (later) remote clients send.

#include <optional>
#include <string>

#include "kernel/literal.h"

namespace leme {

enum class SteeringAction { Set, Force, Unforce, Trigger };

const char* steeringActionName(SteeringAction action);
std::optional<SteeringAction> parseSteeringAction(const std::string& word);

struct SteeringCommand {
    SteeringAction action = SteeringAction::Set;
    std::string target;  // "Inst.Field", "Inst.Field[2]" or, for Trigger, "Inst.EntryPoint"
    Literal value;       // Set and Force only

    bool needsValue() const {
        return action == SteeringAction::Set || action == SteeringAction::Force;
    }
};

}  // namespace leme
