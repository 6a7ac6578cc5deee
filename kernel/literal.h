#pragma once
// A value as the user writes it in scenarios, journals and on the command line: a scalar token
// (true, 3, -1.5e-3, an enum name) or a bracketed list "[a, b, c]". It stays text until it meets
// a field, which knows the type to convert it to (so int64 values keep every digit).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace leme {

struct Literal {
    bool isList = false;
    std::vector<std::string> items;  // one item for a scalar

    std::string toText() const;
};

struct LiteralError {
    std::size_t offset = 0;  // position in the parsed text where the problem is
    std::string message;
};

// Parses a whole value; trailing text other than spaces is an error.
std::optional<Literal> parseLiteral(std::string_view text, LiteralError* error = nullptr);

// Shortest text that reads back to exactly the same double ("0.1", "1e+300", "-0").
std::string formatDouble(double value);

}  // namespace leme
