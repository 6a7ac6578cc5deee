// Journals: every accepted journal formats back to text that reads as the same entries.
#include <cstdlib>

#include "kernel/journal.h"
#include "tests/fuzz/fuzz_input.h"

using namespace leme;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    std::vector<JournalEntry> entries;
    std::string error;
    if (!parseJournal(text, "fuzz.journal", entries, error)) {
        std::vector<std::string> errors;
        std::vector<JournalEntry> good;
        (void)parseJournal(text, "fuzz.journal", good, errors);
        return 0;
    }
    // The round trip: what the journal writer writes, its reader reads back the same.
    const std::string again = formatJournal(entries);
    std::vector<JournalEntry> reread;
    if (!parseJournal(again, "again.journal", reread, error)) std::abort();
    if (formatJournal(reread) != again) std::abort();
    return 0;
}
