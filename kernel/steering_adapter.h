#pragma once
// A steering adapter (thesis 5.3, Figs 5.7 and 5.11) sits between a steering input and a field:
// the value goes through a transfer function (scale and bias), an optional seeded Gaussian noise
// (thesis Table 6.7 node 14), is clamped to [min, max], optionally turns [azimuth, elevation]
// into a unit vector (thesis 6.5 places the Sun at azimuth 70 deg, elevation -2 deg), passes a
// rule (not inhibited; changed by at least the threshold since the last value that passed) and,
// when it passes, is applied to the field and an optional entry point is triggered, so a model
// can keep its state coherent (a new orbital element recomputes the state vector), and an
// optional task is rescheduled to the value as its period (a model's output step).
// Inputs address an adapter as "@Name"; the journal records the final value on the field.

#include <cstdint>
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
    // A task (or a model with a task of its own), empty for none: each value that passes, read
    // as seconds, becomes the task's period too (`reschedule TASK VALUE`), so a model's time-step
    // parameter and its schedule stay one (thesis 6.12's specialised trigger).
    std::string reschedule;
    // Gaussian noise added after scale and bias, each value its own draw, from a generator
    // seeded here: the same commands give the same noise, and the journal has the results.
    double noiseMean = 0.0;
    double noiseStd = 0.0;
    std::uint64_t noiseSeed = 1;
    bool noise = false;
    // [azimuth, elevation] in radians (after scale: scale 0.017453292519943295 takes degrees)
    // -> [cos el cos az, cos el sin az, sin el]
    bool azimuthElevation = false;

    // "NAME -> TARGET scale 1000 min 6.6e6 trigger SCDyn.UpdateStateVector" (scenario syntax);
    // "NAME -> Bar.Thermal_P_SimTimeStep min 0.1 reschedule BarThermal"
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
    // Applies the transfer function and the rule; the message says what a clamp changed. Call
    // commit() once the field took the value (it keeps the value and advances the noise).
    Transfer transfer(const Literal& input) const;
    void commit(const Literal& passed);

    void storeState(StateWriter& writer) const;
    void restoreState(StateReader& reader);

  private:
    AdapterSpec spec_;
    std::vector<double> lastPassed_;  // empty until a value passed
    std::uint64_t noiseDraws_ = 0;    // draws taken so far: the generator's whole state
};

}  // namespace leme
