#include "kernel/steering_adapter.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace leme {

namespace {

bool toDouble(const std::string& text, double& out) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, end, out);
    return ec == std::errc() && ptr == end && std::isfinite(out);
}

}  // namespace

std::string AdapterSpec::toText() const {
    std::string text = name + " -> " + target;
    if (scale != 1.0) text += " scale " + formatDouble(scale);
    if (bias != 0.0) text += " bias " + formatDouble(bias);
    if (min) text += " min " + formatDouble(*min);
    if (max) text += " max " + formatDouble(*max);
    if (threshold != 0.0) text += " threshold " + formatDouble(threshold);
    if (!trigger.empty()) text += " trigger " + trigger;
    if (inhibited) text += " inhibited";
    return text;
}

bool parseAdapterSpec(const std::vector<std::string>& words, AdapterSpec& spec,
                      std::size_t& badWord, std::string& error) {
    auto fail = [&](std::size_t at, std::string why) {
        badWord = at;
        error = std::move(why);
        return false;
    };
    if (words.size() < 3 || words[1] != "->") {
        return fail(words.empty() ? 0 : std::min<std::size_t>(1, words.size() - 1),
                    "expected: adapter NAME -> FIELD [scale S] [bias B] [min A] [max B] "
                    "[threshold T] [trigger ENTRYPOINT] [inhibited]");
    }
    spec = AdapterSpec{};
    spec.name = words[0];
    if (spec.name.find_first_of("@./[] ") != std::string::npos) {
        return fail(0, "adapter name " + spec.name + " may not contain @ . / [ ]");
    }
    spec.target = words[2];
    for (std::size_t i = 3; i < words.size(); ++i) {
        const std::string& key = words[i];
        if (key == "inhibited") {
            spec.inhibited = true;
            continue;
        }
        if (i + 1 >= words.size()) return fail(i, "\"" + key + "\" needs a value");
        const std::string& value = words[++i];
        if (key == "trigger") {
            spec.trigger = value;
            continue;
        }
        double number = 0;
        if (!toDouble(value, number))
            return fail(i, key + ": expected a number, got \"" + value + "\"");
        if (key == "scale") {
            spec.scale = number;
        } else if (key == "bias") {
            spec.bias = number;
        } else if (key == "min") {
            spec.min = number;
        } else if (key == "max") {
            spec.max = number;
        } else if (key == "threshold") {
            if (number < 0) return fail(i, "threshold must not be negative");
            spec.threshold = number;
        } else {
            return fail(i - 1, "unknown adapter option \"" + key +
                                   "\" (expected scale, bias, min, max, threshold, trigger, "
                                   "inhibited)");
        }
    }
    if (spec.min && spec.max && *spec.min > *spec.max) {
        return fail(2, "min is above max");
    }
    return true;
}

SteeringAdapter::Transfer SteeringAdapter::transfer(const Literal& input) const {
    Transfer t;
    if (spec_.inhibited) {
        t.outcome = Outcome::Refused;
        t.message = "adapter @" + spec_.name + " is inhibited";
        return t;
    }
    t.value = input;
    std::vector<double> numbers;
    bool numeric = true;
    for (std::string& item : t.value.items) {
        double x = 0;
        if (item == "true" || item == "false" || !toDouble(item, x)) {
            numeric = false;  // booleans and enum names pass unchanged
            break;
        }
        x = x * spec_.scale + spec_.bias;
        if (spec_.min) x = std::max(x, *spec_.min);
        if (spec_.max) x = std::min(x, *spec_.max);
        numbers.push_back(x);
        item = formatDouble(x);
    }
    if (numeric && spec_.threshold > 0 && lastPassed_.size() == numbers.size()) {
        double change = 0;
        for (std::size_t i = 0; i < numbers.size(); ++i) {
            change = std::max(change, std::abs(numbers[i] - lastPassed_[i]));
        }
        if (change < spec_.threshold) {
            t.outcome = Outcome::HeldBack;
            t.message = "adapter @" + spec_.name + ": change " + formatDouble(change) +
                        " is below the threshold " + formatDouble(spec_.threshold);
        }
    }
    return t;
}

void SteeringAdapter::commit(const Literal& passed) {
    lastPassed_.clear();
    for (const auto& item : passed.items) {
        double x = 0;
        if (!toDouble(item, x)) {
            lastPassed_.clear();
            return;
        }
        lastPassed_.push_back(x);
    }
}

void SteeringAdapter::storeState(StateWriter& writer) const {
    writer.write<std::uint8_t>(spec_.inhibited ? 1 : 0);
    writer.write<std::uint64_t>(lastPassed_.size());
    for (double x : lastPassed_) writer.write(x);
}

void SteeringAdapter::restoreState(StateReader& reader) {
    spec_.inhibited = reader.read<std::uint8_t>() != 0;
    lastPassed_.resize(reader.read<std::uint64_t>());
    for (double& x : lastPassed_) reader.read(x);
}

}  // namespace leme
