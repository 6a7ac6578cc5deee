#pragma once
// A journal checked whole against a loaded simulator before it runs, so a user learns every
// mistake of the file at once and nothing of it is half-applied: the lines it cannot read, and
// what it cannot do (an unknown field, entry point or task, a value that does not fit, a set on
// a field a force before it holds). Shared by leme-cli, the workbench and the Python module.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/journal.h"
#include "kernel/sim_time.h"

namespace leme {

class Simulator;

// Reads `text` (from `fileName`, for the messages) and checks it against `sim`. Returns every
// error as "file:line:column: error: ..." in line order; when there is none, `entries` holds the
// journal, ready for Simulator::scheduleJournal. With `after`, an entry at or before that time is
// an error (a journal continued from a snapshot or a branch point).
std::vector<std::string> checkJournal(const Simulator& sim, std::string_view text,
                                      const std::string& fileName, std::optional<Nanoseconds> after,
                                      std::vector<JournalEntry>& entries);

// The same for a file on disk (an unreadable file is one error naming it).
std::vector<std::string> checkJournalFile(const Simulator& sim, const std::string& path,
                                          std::optional<Nanoseconds> after,
                                          std::vector<JournalEntry>& entries);

}  // namespace leme
