#pragma once
// Reads scenario text (docs/scenarios.md) into statements that remember where they came from, so
// every later error can say file:line:column. Includes are followed here, in place, with cycles
// refused.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kernel/literal.h"
#include "kernel/sim_time.h"

namespace leme {

struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
};

// "file:line:column: error: message", the form compilers and editors understand.
std::string formatError(const SourceLocation& where, const std::string& message);

struct Token {
    std::string text;
    SourceLocation where;
};

struct ScenarioStatement {
    enum class Kind {
        Epoch,
        MissionStart,
        Model,
        Set,
        Force,
        Link,
        Unlink,
        Task,
        Schedule,
        Adapter,
        Breakpoint
    };
    Kind kind = Kind::Set;
    SourceLocation where;  // the keyword (or the first token of an indented parameter line)
    // Model: name, type.  Set/Force: path.  Link: source, destination.  Unlink: destination.
    // Task: name, then the entry points.  Schedule: task.  Epoch/MissionStart: the UTC text.
    // Adapter: the words after "adapter".  Breakpoint: name, mode (any/all), then one token per
    // rule line (its text; `where` of each token points at the rule).
    std::vector<Token> tokens;
    Literal value;  // Set/Force
    SourceLocation valueWhere;
    // Schedule
    Nanoseconds period = 0;
    Nanoseconds offset = 0;
    std::int64_t repeat = -1;
};

struct ParsedScenario {
    std::vector<ScenarioStatement> statements;
    std::vector<std::string> files;  // every file read, main file first
};

// Parses `path` and what it includes. Returns false with `errors` filled on failure.
bool parseScenarioFile(const std::string& path, ParsedScenario& out,
                       std::vector<std::string>& errors);

}  // namespace leme
