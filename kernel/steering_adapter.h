#pragma once
// A steering adapter (thesis 5.3, Figs 5.7 and 5.11) sits between a steering input and a field:
// the value goes through a transfer function (scale and bias), is clamped to [min, max], passes a
// rule (not inhibited; changed by at least the threshold since the last value that passed) and,
// when it passes, is applied to the field and an optional entry point is triggered, so a model
// can keep its state coherent (a new orbital element recomputes the state vector).
// Inputs address an adapter as "@Name"; the journal records the final value on the field.

#include <optional>
#include <string>
#include <vector>

#include "kernel/literal.h"
#include "kernel/persist.h"
#include "kernel/result.h"

namespace leme {

struct AdapterSpec {
    std::string name;
    std::string target;  // "Instance.Field" or "Instance.Field[i]"
    double scale = 1.0;
    double bias = 0.0;
    std::optional<double> min;
    std::optional<double> max;
    double threshold = 0.0;  // 0: every value passes
    bool inhibited = false;
    std::string trigger;  // "Instance.EntryPoint", empty for none

    // "NAME -> TARGET scale 1000 min 6.6e6 trigger SCDyn.UpdateStateVector" (scenario syntax)
    std::string toText() const;
};

// Parses the words after "adapter" in a scenario (or a GUI's text entry). On error returns false
// and sets the index of the offending word and a message.
bool parseAdapterSpec(const std::vector<std::string>& words, AdapterSpec& spec,
                      std::size_t& badWord, std::string& error);

class SteeringAdapter {
  public:
    explicit SteeringAdapter(AdapterSpec spec) : spec_(std::move(spec)) {}

    const AdapterSpec& spec() const { return spec_; }
    void setInhibited(bool inhibited) { spec_.inhibited = inhibited; }

    enum class Outcome { Pass, HeldBack, Refused };
    struct Transfer {
        Outcome outcome = Outcome::Pass;
        Literal value;        // the final value, when it passes
        std::string message;  // why it was held back or refused
    };
    // Applies the transfer function and the rule. Call commit() once the field took the value.
    Transfer transfer(const Literal& input) const;
    void commit(const Literal& passed);

    void storeState(StateWriter& writer) const;
    void restoreState(StateReader& reader);

  private:
    AdapterSpec spec_;
    std::vector<double> lastPassed_;  // empty until a value passed
};

}  // namespace leme
