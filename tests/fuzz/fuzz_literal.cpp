// Literals and steering arguments: what the console, the journal and leme-cli --set read.
#include "kernel/journal.h"
#include "kernel/literal.h"
#include "tests/fuzz/fuzz_input.h"

using namespace leme;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    LiteralError error;
    (void)parseLiteral(text, &error);
    (void)commentStart(text);
    for (SteeringAction action :
         {SteeringAction::Set, SteeringAction::Force, SteeringAction::Unforce,
          SteeringAction::Trigger, SteeringAction::Link, SteeringAction::Unlink,
          SteeringAction::Reschedule, SteeringAction::Reload, SteeringAction::Assign}) {
        SteeringCommand command;
        std::size_t badOffset = 0;
        std::string message;
        int valueColumn = 0;
        if (parseSteeringArguments(action, text, command, badOffset, message, &valueColumn)) {
            (void)command.argumentsText();
        }
    }
    return 0;
}
