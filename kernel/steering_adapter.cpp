#include "kernel/steering_adapter.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace leme {

namespace {

// SplitMix64 then Box-Muller: a normal draw that depends on (seed, index) only, the same on
// every machine and library (std::normal_distribution is not).
std::uint64_t splitMix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

double normalDraw(std::uint64_t seed, std::uint64_t index) {
    const auto uniform = [](std::uint64_t bits) {  // in (0, 1]
        return (static_cast<double>(bits >> 11) + 1.0) * 0x1.0p-53;
    };
    const double u1 = uniform(splitMix(seed * 2 + 0 + index * 0x632be59bd9b4e019ULL));
    const double u2 = uniform(splitMix(seed * 2 + 1 + index * 0x8cb92ba72f3d8dd7ULL));
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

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
    if (noise) {
        text += " noise " + formatDouble(noiseMean) + " " + formatDouble(noiseStd) + " seed " +
                std::to_string(noiseSeed);
    }
    if (azimuthElevation) text += " azel";
    if (!trigger.empty()) text += " trigger " + trigger;
    if (!reschedule.empty()) text += " reschedule " + reschedule;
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
                    "expected: adapter NAME -> FIELD [scale S] [bias B] [noise MEAN STD [seed N]] "
                    "[min A] [max B] [azel] [threshold T] [trigger ENTRYPOINT] [reschedule TASK] "
                    "[inhibited]");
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
        if (key == "azel") {
            spec.azimuthElevation = true;
            continue;
        }
        if (key == "noise") {
            // noise MEAN STD [seed N]
            if (i + 2 >= words.size())
                return fail(i, "noise needs a mean and a standard deviation");
            if (!toDouble(words[i + 1], spec.noiseMean)) {
                return fail(i + 1, "noise mean: expected a number, got \"" + words[i + 1] + "\"");
            }
            if (!toDouble(words[i + 2], spec.noiseStd) || spec.noiseStd < 0) {
                return fail(i + 2, "noise standard deviation: expected a number >= 0, got \"" +
                                       words[i + 2] + "\"");
            }
            spec.noise = true;
            i += 2;
            if (i + 1 < words.size() && words[i + 1] == "seed") {
                if (i + 2 >= words.size()) return fail(i + 1, "seed needs a value");
                const std::string& seedText = words[i + 2];
                auto [ptr, ec] = std::from_chars(seedText.data(), seedText.data() + seedText.size(),
                                                 spec.noiseSeed);
                if (ec != std::errc() || ptr != seedText.data() + seedText.size()) {
                    return fail(i + 2, "seed: expected a whole number, got \"" + seedText + "\"");
                }
                i += 2;
            }
            continue;
        }
        if (i + 1 >= words.size()) return fail(i, "\"" + key + "\" needs a value");
        const std::string& value = words[++i];
        if (key == "trigger") {
            spec.trigger = value;
            continue;
        }
        if (key == "reschedule") {
            spec.reschedule = value;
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
                                   "\" (expected scale, bias, noise, min, max, azel, threshold, "
                                   "trigger, reschedule, inhibited)");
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
    std::string clamped;
    for (std::size_t k = 0; k < t.value.items.size(); ++k) {
        std::string& item = t.value.items[k];
        double x = 0;
        if (item == "true" || item == "false" || !toDouble(item, x)) {
            numeric = false;  // booleans and enum names pass unchanged
            break;
        }
        x = x * spec_.scale + spec_.bias;
        if (spec_.noise)
            x += spec_.noiseMean + spec_.noiseStd * normalDraw(spec_.noiseSeed, noiseDraws_ + k);
        const double unclamped = x;
        if (spec_.min) x = std::max(x, *spec_.min);
        if (spec_.max) x = std::min(x, *spec_.max);
        if (x != unclamped) {
            clamped +=
                (clamped.empty() ? "" : ", ") + formatDouble(unclamped) + " -> " + formatDouble(x);
        }
        numbers.push_back(x);
        item = formatDouble(x);
    }
    if (!clamped.empty()) {
        t.message = "adapter @" + spec_.name + " clamped " + clamped + " to [" +
                    (spec_.min ? formatDouble(*spec_.min) : "-inf") + ", " +
                    (spec_.max ? formatDouble(*spec_.max) : "inf") + "]";
    }
    if (spec_.azimuthElevation) {
        if (!numeric || numbers.size() != 2) {
            t.outcome = Outcome::Refused;
            t.message = "adapter @" + spec_.name + " takes [azimuth, elevation]";
            return t;
        }
        const double az = numbers[0];
        const double el = numbers[1];
        numbers = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
        t.value.isList = true;
        t.value.items.clear();
        for (double x : numbers) t.value.items.push_back(formatDouble(x));
    }
    if (numeric && spec_.threshold > 0 && lastPassed_.size() == numbers.size()) {
        double change = 0;
        for (std::size_t i = 0; i < numbers.size(); ++i) {
            change = std::max(change, std::abs(numbers[i] - lastPassed_[i]));
        }
        if (change < spec_.threshold) {
            t.outcome = Outcome::HeldBack;
            t.message = "adapter @" + spec_.name + ": change " + formatDouble(change) +
                        " is below the threshold " + formatDouble(spec_.threshold) +
                        "; not applied";
        }
    }
    return t;
}

void SteeringAdapter::commit(const Literal& passed) {
    if (spec_.noise) noiseDraws_ += spec_.azimuthElevation ? 2 : passed.items.size();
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
    writer.write(noiseDraws_);
    writer.write<std::uint64_t>(lastPassed_.size());
    for (double x : lastPassed_) writer.write(x);
}

void SteeringAdapter::restoreState(StateReader& reader) {
    spec_.inhibited = reader.read<std::uint8_t>() != 0;
    reader.read(noiseDraws_);
    lastPassed_.resize(reader.read<std::uint64_t>());
    for (double& x : lastPassed_) reader.read(x);
}

}  // namespace leme
