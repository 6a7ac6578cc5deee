#include "models/thermal/network_description.h"

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <system_error>

namespace leme::models::thermal {

std::size_t NetworkDescription::diffusionCount() const {
    std::size_t n = 0;
    for (const auto& node : nodes) n += node.boundary ? 0 : 1;
    return n;
}

std::size_t NetworkDescription::boundaryCount() const { return nodes.size() - diffusionCount(); }

std::optional<std::size_t> NetworkDescription::find(const std::string& name) const {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i].name == name) return i;
    }
    return std::nullopt;
}

NetworkDescription NetworkDescription::reference() {
    constexpr double r = 0.1;
    constexpr double pi = std::numbers::pi;
    NetworkDescription d;
    d.nodes.push_back({"T", false, 8304.0 * 800.0 * 4.0 / 3.0 * pi * r * r * r, 273.15});
    d.nodes.push_back({"Space", true, 0.0, 3.0});
    d.conductors.push_back({ConductorKind::Radiation, 0, 1, 4.0 * pi * r * r, std::nullopt});
    d.solar.push_back({0, pi * r * r, std::nullopt});
    d.loads.push_back({"Heater", 0, 0.0});
    return d;
}

namespace {

constexpr double kPi = std::numbers::pi;

bool isIdentifier(const std::string& s) {
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
    for (char c : s) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    }
    return true;
}

bool isNodeName(const std::string& s) {
    if (s.empty() || s.find("..") != std::string::npos || s.front() == '.' || s.back() == '.')
        return false;
    for (char c : s) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-')
            return false;
    }
    return true;
}

std::optional<double> number(const std::string& text) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    auto [p, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || p != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

// What an option accepts.
enum class Rule { Positive, NonNegative, Fraction, OpenFraction, Any };

struct OptionSpec {
    const char* name;
    Rule rule;
};

class LineReader {
  public:
    LineReader(const DescriptionLine& line, NetworkDescription& net,
               std::map<std::string, SourceLocation>& declared,
               std::vector<DescriptionError>& errors)
        : line_(line), net_(net), declared_(declared), errors_(errors) {}

    void read() {
        const std::string& k = line_[0].text;
        if (k == "node") {
            node();
        } else if (k == "boundary") {
            boundary();
        } else if (k == "chain") {
            chain();
        } else if (k == "conductor") {
            conductor();
        } else if (k == "radiation") {
            radiation();
        } else if (k == "solar") {
            solar();
        } else if (k == "earth") {
            earth();
        } else if (k == "load") {
            load();
        } else {
            fail(line_[0], "unknown network line \"" + k +
                               "\" (expected node, boundary, chain, conductor, radiation, solar, "
                               "earth or load; a field is set with FIELD = VALUE)");
        }
    }

  private:
    void fail(const Token& at, const std::string& message) {
        errors_.push_back({at.where, message});
        failed_ = true;
    }
    // The token after the last one, for "missing" messages: the line's last word.
    const Token& last() const { return line_.back(); }

    bool need(std::size_t count, const std::string& form) {
        if (line_.size() >= count) return true;
        fail(last(), "expected: " + form);
        return false;
    }

    std::optional<double> value(const Token& token, Rule rule, const std::string& what) {
        auto v = number(token.text);
        if (!v) {
            fail(token, what + ": expected a number, got \"" + token.text + "\"");
            return std::nullopt;
        }
        bool ok = true;
        std::string range;
        switch (rule) {
            case Rule::Positive:
                ok = *v > 0.0;
                range = "greater than 0";
                break;
            case Rule::NonNegative:
                ok = *v >= 0.0;
                range = "0 or more";
                break;
            case Rule::Fraction:
                ok = *v >= 0.0 && *v <= 1.0;
                range = "in [0, 1]";
                break;
            case Rule::OpenFraction:
                ok = *v > 0.0 && *v <= 1.0;
                range = "in (0, 1]";
                break;
            case Rule::Any:
                break;
        }
        if (!ok) {
            fail(token, what + " must be " + range + ", got " + token.text);
            return std::nullopt;
        }
        return v;
    }

    // KEY VALUE pairs from `from` on, each key once, keys from `specs` only.
    std::map<std::string, double> options(std::size_t from, const std::vector<OptionSpec>& specs) {
        std::map<std::string, double> out;
        for (std::size_t i = from; i < line_.size(); i += 2) {
            const Token& key = line_[i];
            const OptionSpec* spec = nullptr;
            for (const auto& s : specs) {
                if (key.text == s.name) spec = &s;
            }
            if (!spec) {
                std::string known;
                for (const auto& s : specs)
                    known += (known.empty() ? "" : ", ") + std::string(s.name);
                fail(key, "unknown option \"" + key.text + "\" (expected " + known + ")");
                return out;
            }
            if (out.count(key.text)) {
                fail(key, "option " + key.text + " given twice");
                return out;
            }
            if (i + 1 >= line_.size()) {
                fail(key, key.text + " needs a value");
                return out;
            }
            auto v = value(line_[i + 1], spec->rule, key.text);
            if (!v) return out;
            out[key.text] = *v;
        }
        return out;
    }

    bool require(const std::map<std::string, double>& got, std::initializer_list<const char*> keys,
                 const std::string& form) {
        if (failed_) return false;
        for (const char* key : keys) {
            if (!got.count(key)) {
                fail(line_[0], line_[0].text + " needs " + key + " (" + form + ")");
                return false;
            }
        }
        return true;
    }

    bool newNode(const Token& name, const std::string& text, bool boundary) {
        if (boundary ? !isIdentifier(text) : !isNodeName(text)) {
            fail(name, boundary ? "boundary name " + text +
                                      " must be letters, digits and _ (it names the field "
                                      "Thermal_P_Boundary_" +
                                      text + ")"
                                : "node name " + text +
                                      " must be letters, digits, _ . and - (no \"..\")");
            return false;
        }
        if (auto it = declared_.find(text); it != declared_.end()) {
            fail(name, "duplicate node " + text + " (first declared at " + it->second.file + ":" +
                           std::to_string(it->second.line) + ")");
            return false;
        }
        declared_[text] = name.where;
        return true;
    }

    // One node or a range PREFIX.i..PREFIX.j of existing nodes.
    std::vector<std::size_t> nodes(const Token& token) {
        const auto dots = token.text.find("..");
        if (dots == std::string::npos) {
            auto index = net_.find(token.text);
            if (!index) {
                fail(token, "unknown node " + token.text +
                                " (declare it above with node, "
                                "boundary or chain)");
                return {};
            }
            return {*index};
        }
        const std::string from = token.text.substr(0, dots);
        const std::string to = token.text.substr(dots + 2);
        auto split = [](const std::string& s, std::string& prefix, long& k) {
            const auto dot = s.rfind('.');
            if (dot == std::string::npos || dot == 0 || dot + 1 >= s.size()) return false;
            prefix = s.substr(0, dot);
            const std::string digits = s.substr(dot + 1);
            auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
            return ec == std::errc() && p == digits.data() + digits.size() && k >= 0;
        };
        std::string p1, p2;
        long a = 0, b = 0;
        if (!split(from, p1, a) || !split(to, p2, b) || p1 != p2 || a > b) {
            fail(token, "a range of nodes is PREFIX.i..PREFIX.j with i <= j, got " + token.text);
            return {};
        }
        std::vector<std::size_t> out;
        for (long k = a; k <= b; ++k) {
            const std::string name = p1 + "." + std::to_string(k);
            auto index = net_.find(name);
            if (!index) {
                fail(token, "unknown node " + name + " in the range " + token.text);
                return {};
            }
            out.push_back(*index);
        }
        return out;
    }

    std::optional<std::size_t> oneNode(const Token& token) {
        if (token.text.find("..") != std::string::npos) {
            fail(token, "one node here, not a range");
            return std::nullopt;
        }
        auto n = nodes(token);
        if (n.empty()) return std::nullopt;
        return n.front();
    }

    // ρ·Cp·V from density, cp and volume or sphere; or the capacitance given.
    std::optional<double> capacitance(const std::map<std::string, double>& o,
                                      const std::string& form) {
        if (o.count("capacitance")) {
            if (o.count("density") || o.count("cp") || o.count("volume") || o.count("sphere")) {
                fail(line_[0], "give capacitance, or density, cp and volume (or sphere), not both");
                return std::nullopt;
            }
            return o.at("capacitance");
        }
        if (!require(o, {"density", "cp"}, form)) return std::nullopt;
        if (o.count("volume") == o.count("sphere")) {
            fail(line_[0], "give one of volume or sphere (" + form + ")");
            return std::nullopt;
        }
        const double r = o.count("sphere") ? o.at("sphere") : 0.0;
        const double volume = o.count("volume") ? o.at("volume") : 4.0 / 3.0 * kPi * r * r * r;
        return o.at("density") * o.at("cp") * volume;
    }

    void node() {
        const std::string form =
            "node NAME capacitance C temperature T, or node NAME density RHO cp CP (volume V | "
            "sphere R) temperature T";
        if (!need(3, form)) return;
        const Token& name = line_[1];
        auto o = options(2, {{"capacitance", Rule::Positive},
                             {"density", Rule::Positive},
                             {"cp", Rule::Positive},
                             {"volume", Rule::Positive},
                             {"sphere", Rule::Positive},
                             {"temperature", Rule::Positive}});
        if (!require(o, {"temperature"}, form)) return;
        auto c = capacitance(o, form);
        if (!c || !newNode(name, name.text, false)) return;
        net_.nodes.push_back({name.text, false, *c, o.at("temperature")});
    }

    void boundary() {
        if (line_.size() != 3) {
            fail(line_.size() > 3 ? line_[3] : last(), "expected: boundary NAME TEMPERATURE");
            return;
        }
        auto t = value(line_[2], Rule::Positive, "boundary temperature (K)");
        if (!t || !newNode(line_[1], line_[1].text, true)) return;
        net_.nodes.push_back({line_[1].text, true, 0.0, *t});
    }

    void chain() {
        const std::string form =
            "chain PREFIX N length L area A conductivity K density RHO cp CP temperature T";
        if (!need(3, form)) return;
        const Token& prefix = line_[1];
        const Token& count = line_[2];
        long n = 0;
        auto [p, ec] = std::from_chars(count.text.data(), count.text.data() + count.text.size(), n);
        if (ec != std::errc() || p != count.text.data() + count.text.size() || n < 1 ||
            n > 1'000'000) {
            fail(count,
                 "chain: expected a node count from 1 to 1000000, got \"" + count.text + "\"");
            return;
        }
        auto o = options(3, {{"length", Rule::Positive},
                             {"area", Rule::Positive},
                             {"conductivity", Rule::Positive},
                             {"density", Rule::Positive},
                             {"cp", Rule::Positive},
                             {"temperature", Rule::Positive}});
        if (!require(o, {"length", "area", "conductivity", "density", "cp", "temperature"}, form))
            return;
        if (!isNodeName(prefix.text)) {
            fail(prefix, "chain prefix " + prefix.text + " must be letters, digits, _ . and -");
            return;
        }
        const double dx = o.at("length") / static_cast<double>(n);
        const double c = o.at("density") * o.at("cp") * o.at("area") * dx;
        const double g = o.at("conductivity") * o.at("area") / dx;
        const std::size_t first = net_.nodes.size();
        for (long k = 1; k <= n; ++k) {
            const std::string name = prefix.text + "." + std::to_string(k);
            if (!newNode(prefix, name, false)) return;
            net_.nodes.push_back({name, false, c, o.at("temperature")});
        }
        for (std::size_t i = first; i + 1 < net_.nodes.size(); ++i) {
            net_.conductors.push_back({ConductorKind::Linear, i, i + 1, g, std::nullopt});
        }
    }

    // Checks a conductor's two ends: not the same node, not two boundaries.
    bool ends(const Token& at, std::size_t a, std::size_t b) {
        if (a == b) {
            fail(at, "a conductor joins two different nodes (" + net_.nodes[a].name + " twice)");
            return false;
        }
        if (net_.nodes[a].boundary && net_.nodes[b].boundary) {
            fail(at, "a conductor between two boundary nodes (" + net_.nodes[a].name + ", " +
                         net_.nodes[b].name + ") carries nothing the network solves");
            return false;
        }
        return true;
    }

    void conductor() {
        const std::string form =
            "conductor NODES NODE G, or conductor NODES NODE conductivity K "
            "area A length L (G = K·A/L, W/K)";
        if (!need(4, form)) return;
        const auto from = nodes(line_[1]);
        const auto to = oneNode(line_[2]);
        if (from.empty() || !to) return;
        double g = 0.0;
        if (line_.size() == 4) {
            auto v = value(line_[3], Rule::Positive, "conductance (W/K)");
            if (!v) return;
            g = *v;
        } else {
            auto o = options(3, {{"conductivity", Rule::Positive},
                                 {"area", Rule::Positive},
                                 {"length", Rule::Positive}});
            if (!require(o, {"conductivity", "area", "length"}, form)) return;
            g = o.at("conductivity") * o.at("area") / o.at("length");
        }
        for (std::size_t a : from) {
            if (!ends(line_[1], a, *to)) return;
            net_.conductors.push_back({ConductorKind::Linear, a, *to, g, std::nullopt});
        }
    }

    void radiation() {
        const std::string form =
            "radiation NODES NODE (area A | sphere R) [view F] [emissivity E] (σ·ε·A·F)";
        if (!need(4, form)) return;
        const auto from = nodes(line_[1]);
        const auto to = oneNode(line_[2]);
        if (from.empty() || !to) return;
        auto o = options(3, {{"area", Rule::Positive},
                             {"sphere", Rule::Positive},
                             {"view", Rule::OpenFraction},
                             {"emissivity", Rule::Fraction}});
        if (failed_) return;
        if (o.count("area") == o.count("sphere")) {
            fail(line_[0], "give one of area or sphere (" + form + ")");
            return;
        }
        const double r = o.count("sphere") ? o.at("sphere") : 0.0;
        const double area = o.count("area") ? o.at("area") : 4.0 * kPi * r * r;
        const double view = o.count("view") ? o.at("view") : 1.0;
        std::optional<double> eps;
        if (o.count("emissivity")) eps = o.at("emissivity");
        for (std::size_t a : from) {
            if (!ends(line_[1], a, *to)) return;
            net_.conductors.push_back({ConductorKind::Radiation, a, *to, area * view, eps});
        }
    }

    void solar() {
        const std::string form = "solar NODES (area A | sphere R) [absorptivity A]";
        if (!need(3, form)) return;
        const auto on = nodes(line_[1]);
        if (on.empty()) return;
        auto o = options(2, {{"area", Rule::Positive},
                             {"sphere", Rule::Positive},
                             {"absorptivity", Rule::Fraction}});
        if (failed_) return;
        if (o.count("area") == o.count("sphere")) {
            fail(line_[0], "give one of area or sphere (" + form + ")");
            return;
        }
        const double r = o.count("sphere") ? o.at("sphere") : 0.0;
        const double area = o.count("area") ? o.at("area") : kPi * r * r;  // the disc it shows
        std::optional<double> alpha;
        if (o.count("absorptivity")) alpha = o.at("absorptivity");
        for (std::size_t n : on) {
            if (net_.nodes[n].boundary) {
                fail(line_[1], "sunlight on the boundary node " + net_.nodes[n].name +
                                   " changes nothing: its temperature is fixed");
                return;
            }
            net_.solar.push_back({n, area, alpha});
        }
    }

    // The Earth's infrared and albedo on NODES: a nadir-facing plate of `area`, a sphere of
    // radius `sphere`, or either with a fixed `view` factor.
    void earth() {
        const std::string form =
            "earth NODES (area A | sphere R) [view F] [absorptivity A] [emissivity E]";
        if (!need(3, form)) return;
        const auto on = nodes(line_[1]);
        if (on.empty()) return;
        auto o = options(2, {{"area", Rule::Positive},
                             {"sphere", Rule::Positive},
                             {"view", Rule::OpenFraction},
                             {"absorptivity", Rule::Fraction},
                             {"emissivity", Rule::Fraction}});
        if (failed_) return;
        if (o.count("area") == o.count("sphere")) {
            fail(line_[0], "give one of area or sphere (" + form + ")");
            return;
        }
        EarthLoad load;
        const double r = o.count("sphere") ? o.at("sphere") : 0.0;
        load.area = o.count("area") ? o.at("area") : 4.0 * kPi * r * r;
        load.view = o.count("sphere") ? EarthView::Sphere : EarthView::NadirPlate;
        if (o.count("view")) {
            load.view = EarthView::Fixed;
            load.viewFactor = o.at("view");
        }
        if (o.count("absorptivity")) load.absorptivity = o.at("absorptivity");
        if (o.count("emissivity")) load.emissivity = o.at("emissivity");
        for (std::size_t n : on) {
            if (net_.nodes[n].boundary) {
                fail(line_[1], "Earth loads on the boundary node " + net_.nodes[n].name +
                                   " change nothing: its temperature is fixed");
                return;
            }
            load.node = n;
            net_.earth.push_back(load);
        }
    }

    void load() {
        if (line_.size() < 3 || line_.size() > 4) {
            fail(line_.size() > 4 ? line_[4] : last(), "expected: load NAME NODE [POWER]");
            return;
        }
        const Token& name = line_[1];
        if (!isIdentifier(name.text)) {
            fail(name, "load name " + name.text +
                           " must be letters, digits and _ (it names the input Thermal_U_Load_" +
                           name.text + ")");
            return;
        }
        for (const auto& l : net_.loads) {
            if (l.name == name.text) {
                fail(name, "duplicate load " + name.text);
                return;
            }
        }
        auto node = oneNode(line_[2]);
        if (!node) return;
        if (net_.nodes[*node].boundary) {
            fail(line_[2], "a load on the boundary node " + net_.nodes[*node].name +
                               " changes nothing: its temperature is fixed");
            return;
        }
        double power = 0.0;
        if (line_.size() == 4) {
            auto v = value(line_[3], Rule::Any, "load power (W)");
            if (!v) return;
            power = *v;
        }
        net_.loads.push_back({name.text, *node, power});
    }

    const DescriptionLine& line_;
    NetworkDescription& net_;
    std::map<std::string, SourceLocation>& declared_;
    std::vector<DescriptionError>& errors_;
    bool failed_ = false;
};

}  // namespace

std::vector<DescriptionError> parseNetwork(const std::vector<DescriptionLine>& lines,
                                           const SourceLocation& block, NetworkDescription& out) {
    std::vector<DescriptionError> errors;
    std::map<std::string, SourceLocation> declared;
    for (const DescriptionLine& line : lines) {
        if (line.empty()) continue;
        LineReader(line, out, declared, errors).read();
    }
    if (errors.empty() && out.diffusionCount() == 0) {
        errors.push_back({block,
                          "a thermal network needs at least one diffusion node (node or "
                          "chain lines in its block)"});
    }
    return errors;
}

}  // namespace leme::models::thermal
