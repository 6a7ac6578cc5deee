#pragma once
// A steering command: what the journal records and replays, and what the GUI, the console,
// leme-cli and (later) remote clients send. One vocabulary for every front end:
//   set PATH VALUE | force PATH VALUE | unforce PATH | trigger ENTRYPOINT
//   link FROM -> TO | unlink TO | reschedule TASK PERIOD [OFFSET]
//   reload INSTANCE [HASH]   (a script model's code, with the content hash of what was loaded)
//   assign TASK THREAD       (the thread a task runs on; results are the same bits on any)

#include <optional>
#include <string>

#include "kernel/literal.h"
#include "kernel/sim_time.h"

namespace leme {

enum class SteeringAction {
    Set,
    Force,
    Unforce,
    Trigger,
    Link,
    Unlink,
    Reschedule,
    Reload,
    Assign
};

const char* steeringActionName(SteeringAction action);
std::optional<SteeringAction> parseSteeringAction(const std::string& word);

struct SteeringCommand {
    SteeringAction action = SteeringAction::Set;
    // "Inst.Field", "Inst.Field[2]"; for Trigger "Inst.EntryPoint"; for Link and Unlink the
    // destination input; for Reschedule the task.
    std::string target;
    Literal value;            // Set and Force only
    std::string source;       // Link only: the output, "Inst.Field" or "Inst.Field[2]"
    Nanoseconds period = 0;   // Reschedule only
    Nanoseconds offset = 0;   // Reschedule only: the new times are offset + k * period
    std::string contentHash;  // Reload only: the code's hash (journaled; a replay checks it)
    std::size_t thread = 0;   // Assign only: 0 is the simulation thread
    // Who sent it ("remote:alice"), or empty. Journaled as a trailing "# by ORIGIN" comment, so
    // it changes nothing the command does and a journal without it reads as before.
    std::string origin;

    bool needsValue() const {
        return action == SteeringAction::Set || action == SteeringAction::Force;
    }
    // The command's words after the action, as the journal and the console write them.
    std::string argumentsText() const;
};

}  // namespace leme
