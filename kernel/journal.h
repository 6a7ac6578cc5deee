#pragma once
// The steering journal: every applied steering command with its simulation time, one a line,
// in a text a person can read and edit (docs/journal.md):
//   # time_s  command  path                      value
//   30        force    STR.STR_Y_Valid           false
//   120.5     unforce  STR.STR_Y_Valid

#include <string>
#include <string_view>
#include <vector>

#include "kernel/sim_time.h"
#include "kernel/steering_command.h"

namespace leme {

struct JournalEntry {
    Nanoseconds time = 0;
    SteeringCommand command;
    int line = 0;  // where it was read from, for messages (0 when made live)
};

std::string formatJournalEntry(const JournalEntry& entry);
std::string formatJournal(const std::vector<JournalEntry>& entries);

// Reads a journal. On error returns false and sets `error` to "file:line:column: error: ...".
// Entries must be in time order (a journal is a history).
bool parseJournal(std::string_view text, const std::string& fileName,
                  std::vector<JournalEntry>& entries, std::string& error);

}  // namespace leme
