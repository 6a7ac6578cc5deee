#include "kernel/breakpoint.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "kernel/field.h"
#include "kernel/field_string.h"
#include "kernel/simulator.h"

namespace leme {

namespace {

struct OpName {
    const char* text;
    BreakOp op;
};
constexpr OpName kOps[] = {
    {"<", BreakOp::Less},          {"<=", BreakOp::LessEqual},    {">", BreakOp::Greater},
    {">=", BreakOp::GreaterEqual}, {"==", BreakOp::Equal},        {"!=", BreakOp::NotEqual},
    {"crosses", BreakOp::Crosses}, {"changes", BreakOp::Changes}, {"runs", BreakOp::Runs}};

// A string has no number to compare, but "changes" must see a new text: its FNV-1a hash, cut to
// the 53 bits a double holds exactly, stands for it.
double textFingerprint(std::string_view text) {
    std::uint64_t hash = 14695981039346656037ull;
    for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
    return static_cast<double>(hash >> 11);
}

std::vector<double> currentValues(const BreakRule& rule) {
    std::vector<double> values;
    if (!rule.field) return values;
    if (rule.field->type() == FieldType::String) {
        // The field is a view onto the model's own FieldString: read it in place.
        const auto* text = reinterpret_cast<const FieldString*>(rule.field->data());
        values.push_back(textFingerprint(text->view()));
        return values;
    }
    if (rule.element) {
        values.push_back(rule.field->elementAsDouble(*rule.element));
    } else {
        for (std::size_t i = 0; i < rule.field->count(); ++i) {
            values.push_back(rule.field->elementAsDouble(i));
        }
    }
    return values;
}

bool holds(const BreakRule& rule, const std::vector<double>& now) {
    switch (rule.op) {
        case BreakOp::Runs:
            return rule.entryPoint->runs != rule.previousRuns;
        case BreakOp::Changes:
            return now != rule.previous;
        case BreakOp::Crosses: {
            if (rule.previous.empty()) return false;
            const double before = rule.previous[0], after = now[0], v = rule.value;
            return (before < v && after >= v) || (before > v && after <= v);
        }
        case BreakOp::Less:
            return now[0] < rule.value;
        case BreakOp::LessEqual:
            return now[0] <= rule.value;
        case BreakOp::Greater:
            return now[0] > rule.value;
        case BreakOp::GreaterEqual:
            return now[0] >= rule.value;
        case BreakOp::Equal:
            return now[0] == rule.value;
        case BreakOp::NotEqual:
            return now[0] != rule.value;
    }
    return false;
}

Result resolve(BreakRule& rule, const Simulator& sim) {
    if (rule.op == BreakOp::Runs) {
        rule.entryPoint = sim.findEntryPoint(rule.path);
        if (!rule.entryPoint) return Result::failure("unknown entry point " + rule.path);
        rule.previousRuns = rule.entryPoint->runs;
        return Result::success();
    }
    rule.field = sim.findField(rule.path);
    if (!rule.field) return Result::failure("unknown field " + rule.path);
    if (rule.element && (*rule.element >= rule.field->count() || rule.field->count() == 1)) {
        return Result::failure(rule.path + ": element [" + std::to_string(*rule.element) +
                               "] does not exist");
    }
    if (rule.field->type() == FieldType::String && rule.op != BreakOp::Changes) {
        return Result::failure(rule.text + ": a string field can only be watched with \"" +
                               rule.path + " changes\"");
    }
    if (rule.op != BreakOp::Changes && !rule.element && rule.field->count() != 1) {
        return Result::failure(rule.text + ": compare one element, like " + rule.path + "[0]");
    }
    if (!rule.valueName.empty()) {
        const auto& names = rule.field->meta().enumNames;
        const auto it = std::find(names.begin(), names.end(), rule.valueName);
        if (rule.field->type() != FieldType::Enum || it == names.end()) {
            std::string known;
            for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
            return Result::failure(rule.text + ": " + rule.valueName +
                                   (known.empty() ? " is not a number"
                                                  : " is not one of the values " + known));
        }
        rule.value = static_cast<double>(it - names.begin());
    }
    rule.previous = currentValues(rule);
    return Result::success();
}

}  // namespace

bool parseBreakRule(const std::string& text, BreakRule& rule, std::string& error) {
    std::istringstream in(text);
    std::string target, op, value, extra;
    in >> target >> op;
    rule = BreakRule{};
    rule.text = text;
    bool known = false;
    for (const auto& o : kOps) {
        if (op == o.text) {
            rule.op = o.op;
            known = true;
        }
    }
    if (target.empty() || !known) {
        error = "breakpoint \"" + text +
                "\": expected PATH OP VALUE (OP: < <= > >= == != crosses), PATH changes, or "
                "ENTRYPOINT runs";
        return false;
    }
    const bool needsValue = rule.op != BreakOp::Changes && rule.op != BreakOp::Runs;
    if (needsValue) {
        in >> value;
        const char* begin = value.data();
        const char* end = begin + value.size();
        if (value == "true" || value == "false") {
            rule.value = value == "true" ? 1.0 : 0.0;
        } else {
            auto [ptr, ec] = std::from_chars(begin, end, rule.value);
            const bool name = !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
                return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
            }) && std::isalpha(static_cast<unsigned char>(value.front()));
            if (name) {
                rule.valueName = value;  // an enumeration's name, checked against the field
            } else if (value.empty() || ec != std::errc() || ptr != end ||
                       !std::isfinite(rule.value)) {
                error = "breakpoint \"" + text + "\": expected a number or an enumeration name "
                        "after " + op;
                return false;
            }
        }
    }
    if (in >> extra) {
        error = "breakpoint \"" + text + "\": unexpected \"" + extra + "\"";
        return false;
    }
    auto address = parseFieldAddress(target);
    if (!address) {
        error = "breakpoint \"" + text + "\": bad path " + target;
        return false;
    }
    rule.path = address->path;
    rule.element = address->element;
    return true;
}

Result BreakpointSet::add(Breakpoint breakpoint, const Simulator& simulator) {
    if (breakpoint.rules.empty())
        return Result::failure("breakpoint " + breakpoint.name + " has no rules");
    for (BreakRule& rule : breakpoint.rules) {
        if (Result r = resolve(rule, simulator); !r) return r;
    }
    for (Breakpoint& existing : breakpoints_) {
        if (existing.name == breakpoint.name) {
            existing = std::move(breakpoint);
            return Result::success();
        }
    }
    breakpoints_.push_back(std::move(breakpoint));
    return Result::success();
}

Result BreakpointSet::remove(const std::string& name) {
    const auto before = breakpoints_.size();
    std::erase_if(breakpoints_, [&](const Breakpoint& b) { return b.name == name; });
    return before == breakpoints_.size() ? Result::failure("no breakpoint " + name)
                                         : Result::success();
}

Result BreakpointSet::setEnabled(const std::string& name, bool enabled) {
    for (Breakpoint& b : breakpoints_) {
        if (b.name == name) {
            b.enabled = enabled;
            return Result::success();
        }
    }
    return Result::failure("no breakpoint " + name);
}

std::optional<BreakpointSet::Hit> BreakpointSet::evaluate() {
    std::optional<Hit> fired;
    for (Breakpoint& b : breakpoints_) {
        bool any = false, all = true;
        std::string which;
        for (BreakRule& rule : b.rules) {
            const std::vector<double> now = currentValues(rule);
            const bool h = holds(rule, now);
            if (h && which.empty()) which = rule.text;
            any = any || h;
            all = all && h;
            rule.previous = now;
            if (rule.entryPoint) rule.previousRuns = rule.entryPoint->runs;
        }
        const bool condition = b.requireAll ? all : any;
        const bool fires = b.enabled && condition && !b.holding;
        b.holding = condition;
        if (fires && !fired) {
            fired = Hit{b.name, b.requireAll && b.rules.size() > 1 ? "all of its rules" : which};
        }
    }
    return fired;
}

void BreakpointSet::storeState(StateWriter& writer) const {
    writer.write<std::uint64_t>(breakpoints_.size());
    for (const Breakpoint& b : breakpoints_) {
        writer.writeString(b.name);
        writer.write<std::uint8_t>(b.requireAll);
        writer.write<std::uint8_t>(b.enabled);
        writer.write<std::uint8_t>(b.holding);
        writer.write<std::uint64_t>(b.rules.size());
        for (const BreakRule& r : b.rules) {
            writer.writeString(r.text);
            writer.write<std::uint64_t>(r.previous.size());
            for (double x : r.previous) writer.write(x);
            writer.write(r.previousRuns);
        }
    }
}

void BreakpointSet::restoreState(StateReader& reader, const Simulator& simulator) {
    std::vector<Breakpoint> restored(reader.read<std::uint64_t>());
    for (Breakpoint& b : restored) {
        b.name = reader.readString();
        b.requireAll = reader.read<std::uint8_t>() != 0;
        b.enabled = reader.read<std::uint8_t>() != 0;
        b.holding = reader.read<std::uint8_t>() != 0;
        b.rules.resize(reader.read<std::uint64_t>());
        for (BreakRule& r : b.rules) {
            std::string error;
            if (!parseBreakRule(reader.readString(), r, error)) throw std::runtime_error(error);
            if (Result res = resolve(r, simulator); !res) throw std::runtime_error(res.message);
            r.previous.resize(reader.read<std::uint64_t>());
            for (double& x : r.previous) reader.read(x);
            reader.read(r.previousRuns);
        }
    }
    breakpoints_ = std::move(restored);
}

}  // namespace leme
