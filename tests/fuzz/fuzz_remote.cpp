// The remote steering protocol (remote/protocol.cpp, docs/remote.md): what a WebSocket client
// sends, without a socket. Every text is a message or an error that says why; a steering command
// it accepts is journaled with the others, so its journal line must read back as the same
// command (a newline in a value would split it, and a replay would run something else). The
// same bytes go to the HTTP request head parser, which sees a client before the handshake.
#include <cstdlib>

#include "kernel/journal.h"
#include "remote/http_responder.h"
#include "remote/protocol.h"
#include "tests/fuzz/fuzz_input.h"

using namespace leme;
using namespace leme::remote;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray text(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    ClientMessage message;
    QString error;
    if (!parseClientMessage(text, message, error)) {
        if (error.isEmpty()) std::abort();
        (void)encode(errorMessage(error, 1, message.id));
    } else if (message.type == ClientMessageType::Steer) {
        const std::string line = formatJournal({JournalEntry{.command = message.command}});
        std::vector<JournalEntry> entries;
        std::string why;
        if (!parseJournal(line, "remote.journal", entries, why)) std::abort();
        if (entries.size() != 1 || formatJournal(entries) != line) std::abort();
    }
    HttpRequest request;
    (void)parseHttpRequest(text, request);
    return 0;
}
