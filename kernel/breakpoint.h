#pragma once
// Breakpoints (thesis 3.3.4, 6.12 Fig 6.55): rules on field values and on entry points, combined
// with any/all, each breakpoint enabled or disabled. They are checked after every instant; when
// one fires the simulation holds at the end of that step. A breakpoint fires when its condition
// comes true: having fired, it fires again only after the condition was false at an instant, so
// resuming from a hit (or from a snapshot taken at it) runs on instead of holding at once.
//
// Rule text: "PATH OP VALUE" with OP one of < <= > >= == != crosses, "PATH changes", or
// "ENTRYPOINT runs". PATH may index an element: "SCDynamics.SCDyn_Y_Position_J[2] > 0". An
// enumeration compares with its names as with its numbers: "AttDet.AttDet_Y_Mode == TRIAD".

#include <optional>
#include <string>
#include <vector>

#include "kernel/persist.h"
#include "kernel/result.h"

namespace leme {

class Simulator;
class Field;
struct EntryPoint;

enum class BreakOp {
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
    Equal,
    NotEqual,
    Crosses,
    Changes,
    Runs
};

struct BreakRule {
    std::string text;
    std::string path;
    std::optional<std::size_t> element;
    BreakOp op = BreakOp::Greater;
    double value = 0.0;
    std::string valueName;  // an enumeration's value by name ("TRIAD"), resolved to `value`
    // Resolved against a simulator:
    const Field* field = nullptr;
    const EntryPoint* entryPoint = nullptr;
    std::vector<double> previous;  // last seen values (crosses, changes)
    std::uint64_t previousRuns = 0;
};

// Parses a rule's text (not yet resolved). Returns false with a message on error.
bool parseBreakRule(const std::string& text, BreakRule& rule, std::string& error);

struct Breakpoint {
    std::string name;
    std::vector<BreakRule> rules;
    bool requireAll = false;  // all rules at once, or any of them
    bool enabled = true;
    bool holding = false;  // its condition held at the last instant (state, kept in snapshots)
};

class BreakpointSet {
  public:
    // Resolves every rule against the simulator; refuses unknown paths or an unindexed vector
    // compared with a number. Replaces a breakpoint of the same name.
    Result add(Breakpoint breakpoint, const Simulator& simulator);
    Result remove(const std::string& name);
    Result setEnabled(const std::string& name, bool enabled);
    const std::vector<Breakpoint>& all() const { return breakpoints_; }
    bool empty() const { return breakpoints_.empty(); }

    struct Hit {
        std::string name;
        std::string rule;  // the rule that held (or "all of its rules")
    };
    // After an instant: the first breakpoint that fired, if any; every rule's memory moves on.
    std::optional<Hit> evaluate();

    void storeState(StateWriter& writer) const;
    // Restores definitions and memories, resolving again against `simulator`.
    void restoreState(StateReader& reader, const Simulator& simulator);

  private:
    std::vector<Breakpoint> breakpoints_;
};

}  // namespace leme
