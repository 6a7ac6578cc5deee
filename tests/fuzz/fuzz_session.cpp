// Session folders: the index, the tree, a node's fields, journal, log and frames. The input is
// the folder's files, each after a line "=== RELATIVE/PATH" (as the seed corpus writes them);
// the session is opened and its first node's history read, as the history panel does.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "kernel/session.h"
#include "kernel/session_history.h"
#include "tests/fuzz/fuzz_input.h"

using namespace leme;
namespace fs = std::filesystem;

namespace {

bool isInside(const fs::path& folder, const fs::path& file) {
    const auto [f, g] = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
    return f == folder.end() && g != file.end();
}

// Writes the files of `text` under `folder`; a name that would leave the folder is skipped.
void writeFolder(const fs::path& folder, std::string_view text) {
    fs::remove_all(folder);
    fs::create_directories(folder);
    constexpr std::size_t npos = std::string_view::npos;
    for (std::size_t at = text.find("=== "); at != npos;) {
        const std::size_t nameEnd = text.find('\n', at);
        if (nameEnd == npos) return;
        const std::string name(text.substr(at + 4, nameEnd - at - 4));
        const std::size_t next = text.find("\n=== ", nameEnd);
        const std::size_t bodyEnd = next == npos ? text.size() : next;
        const std::string_view body = text.substr(nameEnd + 1, bodyEnd - nameEnd - 1);
        const fs::path file = (folder / name).lexically_normal();
        std::error_code ec;
        if (isInside(folder, file)) fs::create_directories(file.parent_path(), ec);
        if (isInside(folder, file) && !ec) {
            std::ofstream(file, std::ios::binary | std::ios::trunc)
                .write(body.data(), std::streamsize(body.size()));
        }
        at = next == npos ? npos : next + 1;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const fs::path folder = fuzz::scratchFolder() / "session";
    writeFolder(folder, fuzz::asText(data, size));
    Session session;
    if (!Session::open(folder.string(), session)) return 0;
    for (const SessionNode& node : session.nodes()) {
        SessionHistory history;
        (void)history.open(session, node.id);
    }
    return 0;
}
