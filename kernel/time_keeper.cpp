#include "kernel/time_keeper.h"

#include <charconv>

#include "kernel/literal.h"

namespace leme {

std::string formatSpeed(const Speed& speed) {
    switch (speed.mode) {
        case SpeedMode::Afap:
            return "afap";
        case SpeedMode::RealTime:
            return "realtime";
        case SpeedMode::Accelerated:
            return "accelerated:" + formatDouble(speed.factor);
    }
    return "afap";
}

bool parseSpeed(const std::string& text, Speed& speed, std::string& error) {
    if (text == "afap") {
        speed = {SpeedMode::Afap, 1.0};
        return true;
    }
    if (text == "realtime") {
        speed = {SpeedMode::RealTime, 1.0};
        return true;
    }
    const std::string prefix = "accelerated:";
    if (text.rfind(prefix, 0) == 0) {
        double factor = 0;
        const char* begin = text.data() + prefix.size();
        const char* end = text.data() + text.size();
        auto [ptr, ec] = std::from_chars(begin, end, factor);
        if (ec != std::errc() || ptr != end || begin == end) {
            error = "accelerated factor \"" + text.substr(prefix.size()) + "\" is not a number";
            return false;
        }
        if (!(factor >= Speed::kMinFactor && factor <= Speed::kMaxFactor)) {
            error = "accelerated factor " + text.substr(prefix.size()) + " is outside [0.01, 1000]";
            return false;
        }
        speed = {SpeedMode::Accelerated, factor};
        return true;
    }
    error = "mode \"" + text + "\" is not afap, realtime or accelerated:FACTOR";
    return false;
}

}  // namespace leme
