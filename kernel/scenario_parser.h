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

// A line of a model block that is not FIELD = VALUE: the words of a description that the model
// type reads before it publishes (a thermal network's nodes and conductors, docs/thermal.md).
using DescriptionLine = std::vector<Token>;

struct DescriptionError {
    SourceLocation where;
    std::string message;
};

// A model type that takes description lines in its block implements this as well as Model. The
// loader hands it the lines (and the `model` line's place, for errors about the whole block)
// before Publish, so what it publishes may depend on them (a double[N] of N nodes), and reports
// every error returned at its file:line:column. A type without it refuses such lines.
class ScenarioDescribed {
  public:
    virtual ~ScenarioDescribed() = default;
    virtual std::vector<DescriptionError> describe(const std::vector<DescriptionLine>& lines,
                                                   const SourceLocation& block) = 0;
    // The scenario's FIELD = VALUE statements for this instance (its block's and later sets, in
    // file order), also before Publish, for a type whose fields depend on a parameter's value
    // (PythonModel's Python_P_Script names the script that declares them). They are applied as
    // usual after Publish.
    virtual std::vector<DescriptionError> preview(
        const std::vector<const struct ScenarioStatement*>& /*sets*/,
        const SourceLocation& /*block*/) {
        return {};
    }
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
        Breakpoint,
        Threads
    };
    Kind kind = Kind::Set;
    SourceLocation where;  // the keyword (or the first token of an indented parameter line)
    // Model: name, type.  Set/Force: path.  Link: source, destination.  Unlink: destination.
    // Task: name, then the entry points.  Schedule: task.  Epoch/MissionStart: the UTC text.
    // Model: its description lines too (below).
    // Adapter: the words after "adapter".  Breakpoint: name, mode (any/all), then one token per
    // rule line (its text; `where` of each token points at the rule).
    std::vector<Token> tokens;
    std::vector<DescriptionLine> description;  // Model: indented lines that are not FIELD = VALUE
    Literal value;                             // Set/Force
    SourceLocation valueWhere;
    // Schedule
    Nanoseconds period = 0;
    Nanoseconds offset = 0;
    std::int64_t repeat = -1;
    std::size_t thread = 0;   // Schedule: the thread the task runs on
    std::size_t threads = 1;  // Threads: how many
};

struct ParsedScenario {
    std::vector<ScenarioStatement> statements;
    std::vector<std::string> files;  // every file read, main file first
};

// Parses `path` and what it includes. Returns false with `errors` filled on failure.
bool parseScenarioFile(const std::string& path, ParsedScenario& out,
                       std::vector<std::string>& errors);

}  // namespace leme
