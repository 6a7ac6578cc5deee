#include "kernel/literal.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>

namespace leme {

namespace {

bool isTokenChar(char c) {
    // '/' lets a device or file path stand bare where a string field takes it.
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
           c == '_' || c == '/';
}

std::size_t skipSpaces(std::string_view text, std::size_t i) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    return i;
}

}  // namespace

std::string quoteString(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string Literal::toText() const {
    if (isString && !items.empty()) return quoteString(items.front());
    if (!isList) return items.empty() ? std::string() : items.front();
    std::string text = "[";
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i) text += ",";
        text += items[i];
    }
    return text + "]";
}

std::optional<Literal> parseLiteral(std::string_view text, LiteralError* error) {
    auto fail = [&](std::size_t at, std::string why) -> std::optional<Literal> {
        if (error) *error = {at, std::move(why)};
        return std::nullopt;
    };
    auto readToken = [&](std::size_t& i, std::string& out) {
        const std::size_t start = i;
        while (i < text.size() && isTokenChar(text[i])) ++i;
        out.assign(text.substr(start, i - start));
        return i > start;
    };

    Literal literal;
    std::size_t i = skipSpaces(text, 0);
    if (i == text.size()) return fail(i, "missing value");
    if (text[i] == '[') {
        literal.isList = true;
        i = skipSpaces(text, i + 1);
        if (i < text.size() && text[i] == ']') {
            ++i;
        } else {
            while (true) {
                std::string item;
                if (!readToken(i, item)) return fail(i, "expected a number in the list");
                literal.items.push_back(item);
                i = skipSpaces(text, i);
                if (i < text.size() && text[i] == ',') {
                    i = skipSpaces(text, i + 1);
                    continue;
                }
                if (i < text.size() && text[i] == ']') {
                    ++i;
                    break;
                }
                return fail(i, "expected ',' or ']' in the list");
            }
        }
    } else if (text[i] == '"') {
        const std::size_t open = i++;
        std::string item;
        while (i < text.size() && text[i] != '"') {
            // A journal is a line a command: a line break in a value would split it.
            if (static_cast<unsigned char>(text[i]) < 0x20 && text[i] != '\t') {
                return fail(i, "a string cannot hold a line break or other control character");
            }
            if (text[i] == '\\') {
                if (i + 1 >= text.size() || (text[i + 1] != '"' && text[i + 1] != '\\')) {
                    return fail(i, "unknown escape in the string (only \\\" and \\\\)");
                }
                ++i;
            }
            item += text[i++];
        }
        if (i >= text.size()) return fail(open, "the string has no closing quote");
        ++i;
        literal.isString = true;
        literal.items.push_back(std::move(item));
    } else {
        std::string item;
        if (!readToken(i, item)) return fail(i, "expected a value");
        literal.items.push_back(item);
    }
    i = skipSpaces(text, i);
    if (i != text.size()) return fail(i, "unexpected text after the value");
    return literal;
}

std::string formatDouble(double value) {
    // Plain decimals where people expect them (7078137, 0.001), exponents for the very large
    // and very small; always the shortest text that reads back to the same double.
    std::array<char, 400> buffer{};
    const double magnitude = std::abs(value);
    const bool plain = value == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
    auto [end, ec] = plain ? std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                           std::chars_format::fixed)
                           : std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    (void)ec;  // 400 characters hold any fixed form in this range
    return std::string(buffer.data(), end);
}

std::size_t commentStart(std::string_view line) {
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted && c == '\\') {
            ++i;  // an escaped quote or backslash stays inside the string
        } else if (c == '"') {
            quoted = !quoted;
        } else if (c == '#' && !quoted) {
            return i;
        }
    }
    return std::string_view::npos;
}

}  // namespace leme
