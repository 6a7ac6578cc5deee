#pragma once
// A value as the user writes it in scenarios, journals and on the command line: a scalar token
// (true, 3, -1.5e-3, an enum name) or a bracketed list "[a, b, c]". It stays text until it meets
// a field, which knows the type to convert it to (so int64 values keep every digit). A string is
// a double-quoted token ("/dev/ttyACM0", with \" and \\ escapes); a bare token such as
// /dev/pts/3 also reads as text when it meets a string field.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace leme {

struct Literal {
    bool isList = false;
    bool isString = false;           // written in double quotes; items[0] is the unescaped text
    std::vector<std::string> items;  // one item for a scalar

    std::string toText() const;
};

struct LiteralError {
    std::size_t offset = 0;  // position in the parsed text where the problem is
    std::string message;
};

// Parses a whole value; trailing text other than spaces is an error.
std::optional<Literal> parseLiteral(std::string_view text, LiteralError* error = nullptr);

// The double-quoted form of a string that parseLiteral reads back to the same text.
std::string quoteString(std::string_view text);
// Where a line's comment starts: the first '#' outside a double-quoted string (npos if none), so
// a quoted value may hold '#'.
std::size_t commentStart(std::string_view line);

// Shortest text that reads back to exactly the same double ("0.1", "1e+300", "-0").
std::string formatDouble(double value);

}  // namespace leme
