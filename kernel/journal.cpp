#include "kernel/journal.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "kernel/atomic_file.h"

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
        case SteeringAction::Link:
            return "link";
        case SteeringAction::Unlink:
            return "unlink";
        case SteeringAction::Reschedule:
            return "reschedule";
        case SteeringAction::Reload:
            return "reload";
        case SteeringAction::Assign:
            return "assign";
    }
    return "set";
}

std::optional<SteeringAction> parseSteeringAction(const std::string& word) {
    if (word == "set") return SteeringAction::Set;
    if (word == "force") return SteeringAction::Force;
    if (word == "unforce") return SteeringAction::Unforce;
    if (word == "trigger") return SteeringAction::Trigger;
    if (word == "link") return SteeringAction::Link;
    if (word == "unlink") return SteeringAction::Unlink;
    if (word == "reschedule") return SteeringAction::Reschedule;
    if (word == "reload") return SteeringAction::Reload;
    if (word == "assign") return SteeringAction::Assign;
    return std::nullopt;
}

std::string SteeringCommand::argumentsText() const {
    switch (action) {
        case SteeringAction::Link:
            return source + " -> " + target;
        case SteeringAction::Reschedule:
            return target + " " + formatSeconds(period) +
                   (offset != 0 ? " " + formatSeconds(offset) : std::string());
        case SteeringAction::Reload:
            return contentHash.empty() ? target : target + " " + contentHash;
        case SteeringAction::Assign:
            return target + " " + std::to_string(thread);
        default:
            return needsValue() ? target + " " + value.toText() : target;
    }
}

std::string formatJournalEntry(const JournalEntry& entry) {
    const SteeringCommand& c = entry.command;
    const std::string first = c.action == SteeringAction::Link ? c.source : c.target;
    // Columns for people; a word as wide as its column keeps one space after it, so the line
    // always reads back.
    auto column = [](std::string word, std::size_t width) {
        word.resize(std::max(word.size() + 1, width), ' ');
        return word;
    };
    std::string line = column(formatSeconds(entry.time), 10) +
                       column(steeringActionName(c.action), 9) + column(first, 34);
    if (c.needsValue()) {
        line += c.value.toText();
    } else if (c.action == SteeringAction::Link) {
        line += "-> " + c.target;
    } else if (c.action == SteeringAction::Reschedule) {
        line += formatSeconds(c.period);
        if (c.offset != 0) line += " " + formatSeconds(c.offset);
    } else if (c.action == SteeringAction::Reload) {
        line += c.contentHash;
    } else if (c.action == SteeringAction::Assign) {
        line += std::to_string(c.thread);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (!c.origin.empty()) line += "  # by " + c.origin;
    return line;
}

std::string formatJournal(const std::vector<JournalEntry>& entries) {
    std::string text = "# time_s  command  path                              value\n";
    for (const auto& e : entries) text += formatJournalEntry(e) + "\n";
    return text;
}

Result writeJournalFile(const std::string& path, const std::vector<JournalEntry>& entries) {
    const std::string text = formatJournal(entries);
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    return writeFileAtomically(path, {p, p + text.size()});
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

bool parseSteeringArguments(SteeringAction action, std::string_view text, SteeringCommand& command,
                            std::size_t& badOffset, std::string& error, int* valueColumn) {
    command = SteeringCommand{};
    command.action = action;
    Cursor cursor{text};
    auto fail = [&](std::size_t at, std::string why) {
        badOffset = at;
        error = std::move(why);
        return false;
    };
    cursor.skipSpaces();
    const std::size_t firstColumn = cursor.pos;
    const std::string first = cursor.word();
    const char* name = steeringActionName(action);
    if (first.empty()) {
        return fail(firstColumn,
                    action == SteeringAction::Reschedule || action == SteeringAction::Assign
                        ? "missing task name"
                    : action == SteeringAction::Trigger ? "missing entry point"
                    : action == SteeringAction::Reload  ? "missing model instance"
                                                        : "missing field path");
    }
    cursor.skipSpaces();
    const std::size_t restColumn = cursor.pos;
    const std::string_view rest = text.substr(cursor.pos);
    switch (action) {
        case SteeringAction::Set:
        case SteeringAction::Force: {
            command.target = first;
            LiteralError literalError;
            auto value = parseLiteral(rest, &literalError);
            if (!value) return fail(restColumn + literalError.offset, literalError.message);
            command.value = *value;
            if (valueColumn) *valueColumn = static_cast<int>(restColumn + 1);
            return true;
        }
        case SteeringAction::Unforce:
        case SteeringAction::Trigger:
        case SteeringAction::Unlink:
            command.target = first;
            if (!rest.empty()) return fail(restColumn, std::string(name) + " takes no value");
            return true;
        case SteeringAction::Link: {
            command.source = first;
            const std::string arrow = cursor.word();
            if (arrow != "->") return fail(restColumn, "expected: link FROM -> TO");
            cursor.skipSpaces();
            const std::size_t toColumn = cursor.pos;
            command.target = cursor.word();
            if (command.target.empty()) return fail(toColumn, "expected: link FROM -> TO");
            if (valueColumn) *valueColumn = static_cast<int>(toColumn + 1);
            cursor.skipSpaces();
            if (cursor.pos != text.size()) return fail(cursor.pos, "unexpected text after TO");
            return true;
        }
        case SteeringAction::Reschedule: {
            command.target = first;
            const std::string periodText = cursor.word();
            auto period = parseSeconds(periodText);
            if (!period || *period <= 0) {
                return fail(restColumn, "expected a period in seconds > 0, got \"" + periodText +
                                            "\" (reschedule TASK PERIOD [OFFSET])");
            }
            command.period = *period;
            if (valueColumn) *valueColumn = static_cast<int>(restColumn + 1);
            cursor.skipSpaces();
            const std::size_t offsetColumn = cursor.pos;
            const std::string offsetText = cursor.word();
            if (!offsetText.empty()) {
                auto offset = parseSeconds(offsetText);
                if (!offset || *offset < 0) {
                    return fail(offsetColumn,
                                "expected an offset in seconds >= 0, got \"" + offsetText + "\"");
                }
                command.offset = *offset;
            }
            cursor.skipSpaces();
            if (cursor.pos != text.size()) return fail(cursor.pos, "unexpected text after OFFSET");
            return true;
        }
        case SteeringAction::Reload: {
            command.target = first;
            command.contentHash = cursor.word();
            if (!command.contentHash.empty() && valueColumn) {
                *valueColumn = static_cast<int>(restColumn + 1);
            }
            cursor.skipSpaces();
            if (cursor.pos != text.size()) {
                return fail(cursor.pos, "unexpected text after HASH (reload INSTANCE [HASH])");
            }
            return true;
        }
        case SteeringAction::Assign: {
            command.target = first;
            const std::string threadText = cursor.word();
            std::size_t thread = 0;
            auto [end, ec] =
                std::from_chars(threadText.data(), threadText.data() + threadText.size(), thread);
            if (threadText.empty() || ec != std::errc() ||
                end != threadText.data() + threadText.size()) {
                return fail(restColumn, "expected a thread number >= 0, got \"" + threadText +
                                            "\" (assign TASK THREAD)");
            }
            command.thread = thread;
            if (valueColumn) *valueColumn = static_cast<int>(restColumn + 1);
            cursor.skipSpaces();
            if (cursor.pos != text.size()) return fail(cursor.pos, "unexpected text after THREAD");
            return true;
        }
    }
    return fail(0, "unknown command");
}

namespace {

// One line's entry; false with the column and the message when the line is wrong.
bool parseJournalLine(std::string_view line, Nanoseconds previous, JournalEntry& entry,
                      std::size_t& column, std::string& message) {
    Cursor cursor{line};
    cursor.skipSpaces();
    const std::size_t timeColumn = cursor.pos;
    const std::string timeText = cursor.word();
    auto fail = [&](std::size_t at, std::string why) {
        column = at;
        message = std::move(why);
        return false;
    };
    auto time = parseSeconds(timeText);
    if (!time) return fail(timeColumn, "expected a time in seconds, got \"" + timeText + "\"");
    if (*time < 0) return fail(timeColumn, "time must not be negative");
    if (*time < previous) {
        return fail(timeColumn, "time " + timeText + " is before the previous entry");
    }
    entry.time = *time;
    cursor.skipSpaces();
    const std::size_t actionColumn = cursor.pos;
    const std::string actionText = cursor.word();
    auto action = parseSteeringAction(actionText);
    if (!action) {
        return fail(actionColumn, "unknown command \"" + actionText +
                                      "\" (expected set, force, unforce, trigger, link, "
                                      "unlink, reschedule, reload or assign)");
    }
    std::string why;
    std::size_t badOffset = 0;
    cursor.skipSpaces();
    const std::size_t argumentsColumn = cursor.pos;
    if (!parseSteeringArguments(*action, line.substr(cursor.pos), entry.command, badOffset, why,
                                &entry.valueColumn)) {
        return fail(argumentsColumn + badOffset, why);
    }
    entry.targetColumn = static_cast<int>(argumentsColumn + 1);
    if (entry.valueColumn) entry.valueColumn += static_cast<int>(argumentsColumn);
    return true;
}

// The sender a line's "# by ORIGIN" comment names (formatJournalEntry writes it), or "".
std::string journalOrigin(std::string_view comment) {
    constexpr std::string_view kMarker = "# by ";
    if (comment.substr(0, kMarker.size()) != kMarker) return {};
    std::string_view origin = comment.substr(kMarker.size());
    while (!origin.empty() && (origin.back() == ' ' || origin.back() == '\t')) {
        origin.remove_suffix(1);
    }
    return std::string(origin);
}

}  // namespace

bool parseJournal(std::string_view text, const std::string& fileName,
                  std::vector<JournalEntry>& entries, std::vector<std::string>& errors) {
    entries.clear();
    errors.clear();
    int lineNumber = 0;
    std::size_t start = 0;
    Nanoseconds previous = INT64_MIN;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++lineNumber;
        start = end + 1;
        const std::size_t hash = commentStart(line);
        std::string_view comment;
        if (hash != std::string_view::npos) {
            comment = line.substr(hash);
            line = line.substr(0, hash);
        }
        if (line.find_first_not_of(" \t") != std::string_view::npos) {
            JournalEntry entry;
            entry.line = lineNumber;
            std::size_t column = 0;
            std::string message;
            if (parseJournalLine(line, previous, entry, column, message)) {
                previous = entry.time;
                entry.command.origin = journalOrigin(comment);
                entries.push_back(std::move(entry));
            } else {
                errors.push_back(fileName + ":" + std::to_string(lineNumber) + ":" +
                                 std::to_string(column + 1) + ": error: " + message);
            }
        }
        if (end == text.size()) break;
    }
    return errors.empty();
}

bool parseJournal(std::string_view text, const std::string& fileName,
                  std::vector<JournalEntry>& entries, std::string& error) {
    std::vector<std::string> errors;
    if (parseJournal(text, fileName, entries, errors)) return true;
    error = errors.front();
    return false;
}

}  // namespace leme
