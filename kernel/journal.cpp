#include "kernel/journal.h"

#include <cstdio>

namespace leme {

const char* steeringActionName(SteeringAction action) {
    switch (action) {
        case SteeringAction::Set:
            return "set";
        case SteeringAction::Force:
            return "force";
        case SteeringAction::Unforce:
            return "unforce";
        case SteeringAction::Trigger:
            return "trigger";
    }
    return "set";
}

std::optional<SteeringAction> parseSteeringAction(const std::string& word) {
    if (word == "set") return SteeringAction::Set;
    if (word == "force") return SteeringAction::Force;
    if (word == "unforce") return SteeringAction::Unforce;
    if (word == "trigger") return SteeringAction::Trigger;
    return std::nullopt;
}

std::string formatJournalEntry(const JournalEntry& entry) {
    const SteeringCommand& c = entry.command;
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, "%-10s%-9s%-34s", formatSeconds(entry.time).c_str(),
                  steeringActionName(c.action), c.target.c_str());
    std::string line = buffer;
    if (c.needsValue()) {
        line += c.value.toText();
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    return line;
}

std::string formatJournal(const std::vector<JournalEntry>& entries) {
    std::string text = "# time_s  command  path                              value\n";
    for (const auto& e : entries) text += formatJournalEntry(e) + "\n";
    return text;
}

namespace {

struct Cursor {
    std::string_view line;
    std::size_t pos = 0;

    void skipSpaces() {
        while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t')) ++pos;
    }
    std::string word() {
        skipSpaces();
        const std::size_t start = pos;
        while (pos < line.size() && line[pos] != ' ' && line[pos] != '\t') ++pos;
        return std::string(line.substr(start, pos - start));
    }
};

}  // namespace

bool parseJournal(std::string_view text, const std::string& fileName,
                  std::vector<JournalEntry>& entries, std::string& error) {
    entries.clear();
    int lineNumber = 0;
    std::size_t start = 0;
    Nanoseconds previous = INT64_MIN;
    auto fail = [&](std::size_t column, const std::string& message) {
        error = fileName + ":" + std::to_string(lineNumber) + ":" + std::to_string(column + 1) +
                ": error: " + message;
        return false;
    };
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++lineNumber;
        start = end + 1;
        const std::size_t hash = commentStart(line);
        if (hash != std::string_view::npos) line = line.substr(0, hash);
        Cursor cursor{line};
        cursor.skipSpaces();
        if (cursor.pos == line.size()) {
            if (end == text.size()) break;
            continue;
        }
        JournalEntry entry;
        entry.line = lineNumber;
        const std::size_t timeColumn = cursor.pos;
        const std::string timeText = cursor.word();
        auto time = parseSeconds(timeText);
        if (!time) return fail(timeColumn, "expected a time in seconds, got \"" + timeText + "\"");
        if (*time < 0) return fail(timeColumn, "time must not be negative");
        if (*time < previous) {
            return fail(timeColumn, "time " + timeText + " is before the previous entry");
        }
        previous = *time;
        entry.time = *time;
        cursor.skipSpaces();
        const std::size_t actionColumn = cursor.pos;
        const std::string actionText = cursor.word();
        auto action = parseSteeringAction(actionText);
        if (!action) {
            return fail(actionColumn, "unknown command \"" + actionText +
                                          "\" (expected set, force, unforce or trigger)");
        }
        entry.command.action = *action;
        cursor.skipSpaces();
        const std::size_t pathColumn = cursor.pos;
        entry.command.target = cursor.word();
        if (entry.command.target.empty()) return fail(pathColumn, "missing field path");
        cursor.skipSpaces();
        const std::size_t valueColumn = cursor.pos;
        const std::string_view rest = line.substr(cursor.pos);
        if (entry.command.needsValue()) {
            LiteralError literalError;
            auto value = parseLiteral(rest, &literalError);
            if (!value) return fail(valueColumn + literalError.offset, literalError.message);
            entry.command.value = *value;
        } else if (!rest.empty()) {
            return fail(valueColumn, std::string(steeringActionName(*action)) + " takes no value");
        }
        entries.push_back(std::move(entry));
        if (end == text.size()) break;
    }
    return true;
}

}  // namespace leme
