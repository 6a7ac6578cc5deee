#pragma once
// Replaying a case study's journal in-process: read the file, parse it, schedule it on the
// simulator (what `leme-cli run --journal` does), failing the test with the parser's
// file:line:column message on an error.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "kernel/journal.h"
#include "kernel/simulator.h"

namespace leme::case_test {

inline ::testing::AssertionResult scheduleJournalFile(Simulator& sim, const std::string& relative) {
    const std::string file = std::string(LEME_SOURCE_DIR) + "/" + relative;
    std::ifstream in(file);
    if (!in) return ::testing::AssertionFailure() << "cannot open " << file;
    std::stringstream text;
    text << in.rdbuf();
    std::vector<JournalEntry> entries;
    std::string error;
    if (!parseJournal(text.str(), file, entries, error)) {
        return ::testing::AssertionFailure() << error;
    }
    sim.scheduleJournal(std::move(entries), file);
    return ::testing::AssertionSuccess();
}

}  // namespace leme::case_test
