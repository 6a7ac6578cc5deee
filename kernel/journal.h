#pragma once
// The steering journal: every applied steering command with its simulation time, one a line,
// in a text a person can read and edit (docs/journal.md):
//   # time_s  command  path                      value
//   30        force    STR.STR_Y_Valid           false
//   120.5     unforce  STR.STR_Y_Valid
//   200       link     CSSAsbShadow.CSS_Y_Currents[1] -> SunDet.SunDet_U_Currents[0]
//   300       reschedule Dynamics                   10

#include <string>
#include <string_view>
#include <vector>

#include "kernel/result.h"
#include "kernel/sim_time.h"
#include "kernel/steering_command.h"

namespace leme {

struct JournalEntry {
    Nanoseconds time = 0;
    SteeringCommand command;
    int line = 0;          // where it was read from, for messages (0 when made live)
    int targetColumn = 0;  // 1-based columns of the path and of the value (or TO, or PERIOD)
    int valueColumn = 0;
};

// Reads the words of a command after its action ("Inst.Field [1,2,3]", "A.X -> B.Y",
// "Dynamics 10 0"), as the journal, the console and leme-cli write them. On error returns false
// with the offset in `text` of the offending word. `valueColumn`, when given, receives the
// 1-based offset of the value (or TO, or PERIOD) in `text`.
bool parseSteeringArguments(SteeringAction action, std::string_view text, SteeringCommand& command,
                            std::size_t& badOffset, std::string& error, int* valueColumn = nullptr);

std::string formatJournalEntry(const JournalEntry& entry);
std::string formatJournal(const std::vector<JournalEntry>& entries);
// formatJournal's text as a whole file, replaced atomically (kernel/atomic_file.h): killed at any
// point it leaves the previous journal or this one (--write-journal, Python's write_journal).
Result writeJournalFile(const std::string& path, const std::vector<JournalEntry>& entries);

// Reads a journal. On error returns false and sets `error` to "file:line:column: error: ...".
// Entries must be in time order (a journal is a history).
bool parseJournal(std::string_view text, const std::string& fileName,
                  std::vector<JournalEntry>& entries, std::string& error);
// The same, reading on past a wrong line: every line's error, and the entries of the good ones.
bool parseJournal(std::string_view text, const std::string& fileName,
                  std::vector<JournalEntry>& entries, std::vector<std::string>& errors);

}  // namespace leme
