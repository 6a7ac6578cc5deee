#include "kernel/session.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kernel/snapshot_file.h"

namespace leme {

namespace {

namespace fs = std::filesystem;

std::vector<std::byte> bytesOf(const std::string& text) {
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    return {p, p + text.size()};
}

std::string hex(std::uint64_t value) {
    char buffer[20];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
    return buffer;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A node's journal is appended line by line while it records: a last line without its newline
// was cut by a kill (or a power cut) and is not an entry yet, so it is left out, never misread.
std::string_view completeLines(std::string_view text) {
    const std::size_t end = text.rfind('\n');
    return end == std::string_view::npos ? std::string_view() : text.substr(0, end + 1);
}

}  // namespace

Result Session::create(const std::string& directory, const std::string& scenario,
                       std::optional<TaiNanoseconds> epoch, std::uint64_t identity,
                       Session& session, std::vector<std::string> fieldGlobs) {
    for (const auto& glob : fieldGlobs) {
        if (glob.empty() || glob.find_first_of(",\n\r") != std::string::npos) {
            return Result::failure("field glob \"" + glob +
                                   "\": empty, or holds a comma or a newline");
        }
    }
    std::error_code ec;
    if (fs::exists(directory) && !fs::is_empty(directory, ec)) {
        return Result::failure(directory + ": session folder exists and is not empty");
    }
    fs::create_directories(fs::path(directory) / "nodes", ec);
    if (ec) return Result::failure(directory + ": cannot create (" + ec.message() + ")");
    session = Session{};
    session.directory_ = directory;
    session.scenario_ = fs::absolute(scenario).lexically_normal().string();
    session.epoch_ = epoch;
    session.identity_ = identity;
    session.fieldGlobs_ = std::move(fieldGlobs);
    std::string text = "# Leme session\nformat 1\nscenario " + session.scenario_ + "\nidentity " +
                       hex(identity) + "\n";
    if (epoch) text += "epoch " + formatUtc(*epoch) + "\n";
    // Readers that predate it ignore the line: each node's fields.txt describes its frames.
    if (!session.fieldGlobs_.empty()) {
        text += "# recorded besides the state fields (leme-cli run --session-fields)\nfields ";
        for (std::size_t i = 0; i < session.fieldGlobs_.size(); ++i) {
            text += (i ? "," : "") + session.fieldGlobs_[i];
        }
        text += "\n";
    }
    if (Result r =
            writeFileAtomically((fs::path(directory) / "session.txt").string(), bytesOf(text));
        !r) {
        return r;
    }
    return session.saveTree();
}

Result Session::open(const std::string& directory, Session& session) {
    session = Session{};
    session.directory_ = directory;
    const fs::path info = fs::path(directory) / "session.txt";
    std::ifstream in(info);
    if (!in) return Result::failure(directory + ": not a Leme session (no session.txt)");
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        const auto space = line.find(' ');
        const std::string key = line.substr(0, space);
        const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
        if (key == "format") {
            if (value != "1") {
                return Result::failure(info.string() + ":" + std::to_string(number) +
                                       ": session format " + value + " is not one this Leme reads");
            }
        } else if (key == "scenario") {
            session.scenario_ = value;
        } else if (key == "identity") {
            auto [ptr, ec] =
                std::from_chars(value.data(), value.data() + value.size(), session.identity_, 16);
            if (ec != std::errc() || ptr != value.data() + value.size()) {
                return Result::failure(info.string() + ":" + std::to_string(number) +
                                       ": bad identity \"" + value + "\"");
            }
        } else if (key == "fields") {
            std::size_t start = 0;
            while (start <= value.size()) {
                const std::size_t comma = value.find(',', start);
                const std::string glob = value.substr(
                    start, comma == std::string::npos ? std::string::npos : comma - start);
                if (!glob.empty()) session.fieldGlobs_.push_back(glob);
                if (comma == std::string::npos) break;
                start = comma + 1;
            }
        } else if (key == "epoch") {
            session.epoch_ = parseUtc(value);
            if (!session.epoch_) {
                return Result::failure(info.string() + ":" + std::to_string(number) +
                                       ": bad epoch \"" + value + "\"");
            }
        }
    }
    const fs::path tree = fs::path(directory) / "tree.txt";
    std::ifstream treeIn(tree);
    if (!treeIn) return Result::failure(directory + ": session has no tree.txt");
    number = 0;
    while (std::getline(treeIn, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        SessionNode node;
        std::string parent, start, end;
        std::getline(fields, node.id, '\t');
        std::getline(fields, parent, '\t');
        std::getline(fields, start, '\t');
        std::getline(fields, end, '\t');
        std::getline(fields, node.title);
        auto s = parseSeconds(start), e = parseSeconds(end);
        if (node.id.empty() || !s || !e) {
            return Result::failure(tree.string() + ":" + std::to_string(number) +
                                   ": expected ID<TAB>PARENT<TAB>START<TAB>END<TAB>TITLE");
        }
        node.parent = parent == "-" ? "" : parent;
        if (!node.parent.empty() && !session.find(node.parent)) {
            return Result::failure(tree.string() + ":" + std::to_string(number) + ": node " +
                                   node.id + " names parent " + node.parent +
                                   ", which is not listed before it");
        }
        node.start = *s;
        node.end = *e;
        session.nodes_.push_back(node);
    }
    return Result::success();
}

const SessionNode* Session::find(const std::string& id) const {
    for (const auto& n : nodes_) {
        if (n.id == id) return &n;
    }
    return nullptr;
}

std::string Session::nodeDirectory(const std::string& id) const {
    return (fs::path(directory_) / "nodes" / id).string();
}

std::string Session::nextChildId(const std::string& parent) const {
    int highest = 0;
    const std::string prefix = parent + ".";
    for (const auto& n : nodes_) {
        int child = 0;
        const std::string rest = n.parent == parent && n.id.rfind(prefix, 0) == 0
                                     ? n.id.substr(prefix.size())
                                     : std::string();
        auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), child);
        if (!rest.empty() && ec == std::errc() && ptr == rest.data() + rest.size()) {
            highest = std::max(highest, child);
        }
    }
    return prefix + std::to_string(highest + 1);
}

Result Session::saveNode(const SessionNode& node, bool durable) {
    auto it = std::find_if(nodes_.begin(), nodes_.end(),
                           [&](const SessionNode& n) { return n.id == node.id; });
    if (it == nodes_.end()) {
        nodes_.push_back(node);
    } else {
        *it = node;
    }
    return saveTree(durable);
}

Result Session::saveTree(bool durable) const {
    std::string text = "# node\tparent\tstart_s\tend_s\ttitle\n";
    for (const auto& n : nodes_) {
        text += n.id + "\t" + (n.parent.empty() ? "-" : n.parent) + "\t" + formatSeconds(n.start) +
                "\t" + formatSeconds(n.end) + "\t" + n.title + "\n";
    }
    return writeFileAtomically((fs::path(directory_) / "tree.txt").string(), bytesOf(text),
                               durable);
}

std::vector<HistorySegment> Session::history(const std::string& id, Nanoseconds upTo) const {
    std::vector<HistorySegment> chain;
    const SessionNode* node = find(id);
    Nanoseconds limit = upTo;
    while (node) {
        const Nanoseconds from = node->parent.empty() ? -1 : node->start;
        chain.push_back({node->id, from, limit});
        limit = node->start;
        node = node->parent.empty() ? nullptr : find(node->parent);
    }
    std::reverse(chain.begin(), chain.end());
    // A branch before a parent's start would make an empty segment; drop those.
    std::erase_if(chain, [](const HistorySegment& s) { return s.to <= s.from; });
    return chain;
}

Result Session::composedJournal(const std::string& id, Nanoseconds upTo,
                                std::vector<JournalEntry>& entries) const {
    entries.clear();
    for (const HistorySegment& segment : history(id, upTo)) {
        const fs::path path = fs::path(nodeDirectory(segment.node)) / "journal.txt";
        std::vector<JournalEntry> own;
        std::string error;
        const std::string text = readText(path);
        if (!parseJournal(completeLines(text), path.string(), own, error)) {
            return Result::failure(error);
        }
        for (auto& e : own) {
            if (e.time > segment.from && e.time <= segment.to) entries.push_back(e);
        }
    }
    return Result::success();
}

Result Session::keyframeAtOrBefore(const std::string& id, Nanoseconds t, std::string& path,
                                   Nanoseconds& time) const {
    bool found = false;
    for (const HistorySegment& segment : history(id, t)) {
        const fs::path folder = fs::path(nodeDirectory(segment.node)) / "keyframes";
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(folder, ec)) {
            if (entry.path().extension() != ".snap") continue;
            const auto k = parseSeconds(entry.path().stem().string());
            if (!k || *k <= segment.from || *k > segment.to) continue;
            if (!found || *k > time) {
                time = *k;
                path = entry.path().string();
                found = true;
            }
        }
    }
    if (!found) {
        return Result::failure("node " + id +
                               " has no keyframe at or before t=" + formatSeconds(t));
    }
    return Result::success();
}

std::string Session::note(const std::string& id) const {
    return readText(fs::path(nodeDirectory(id)) / "note.txt");
}

Result Session::setNote(const std::string& id, const std::string& text) {
    if (!find(id)) return Result::failure(directory_ + ": no node " + id);
    std::error_code ec;
    fs::create_directories(nodeDirectory(id), ec);
    return writeFileAtomically((fs::path(nodeDirectory(id)) / "note.txt").string(), bytesOf(text));
}

Result Session::recordedFields(const std::string& id, std::vector<std::string>& paths) const {
    const fs::path path = fs::path(nodeDirectory(id)) / "fields.txt";
    std::ifstream in(path);
    if (!in) return Result::failure(path.string() + ": missing");
    paths.clear();
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line[0] != '#') paths.push_back(line);
    }
    return Result::success();
}

}  // namespace leme
