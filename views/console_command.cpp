#include "views/console_command.h"

#include <cctype>

#include "kernel/journal.h"
#include "kernel/literal.h"

namespace leme::views {

namespace {

struct Cursor {
    const std::string& text;
    std::size_t pos = 0;

    void skipSpaces() {
        while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    }
    std::string word() {
        const std::size_t start = pos;
        while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
        return text.substr(start, pos - start);
    }
};

ConsoleParse failure(std::size_t column, const std::string& message) {
    return {std::nullopt, "column " + std::to_string(column + 1) + ": " + message};
}

}  // namespace

ConsoleParse parseConsoleCommand(const std::string& input) {
    std::string line = input.substr(0, input.find('#'));
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    Cursor cursor{line};
    cursor.skipSpaces();
    if (cursor.pos == line.size()) return {};
    const std::size_t actionColumn = cursor.pos;
    const std::string actionText = cursor.word();
    const auto action = parseSteeringAction(actionText);
    if (!action) {
        return failure(actionColumn, "unknown command \"" + actionText +
                                         "\" (expected set, force, unforce, trigger, link, "
                                         "unlink, reschedule, reload or assign)");
    }
    SteeringCommand command;
    std::size_t bad = 0;
    std::string why;
    // The journal's own reading of the words, so the console takes every journal command.
    if (!parseSteeringArguments(*action, std::string_view(line).substr(cursor.pos), command, bad,
                                why)) {
        return failure(cursor.pos + bad, why);
    }
    return {command, {}};
}

}  // namespace leme::views
