#include "python/embed/script_declaration.h"

#include <pybind11/stl.h>

#include <charconv>
#include <map>
#include <sstream>

#include "python/embed/script_runtime.h"

namespace py = pybind11;

namespace leme::python {

namespace {

struct DeclarationError {
    std::string name;  // the field or entry point at fault, to find its line
    std::string message;
};

std::optional<FieldKind> kindOfName(const std::string& name) {
    if (name.find("_U_") != std::string::npos) return FieldKind::Input;
    if (name.find("_Y_") != std::string::npos) return FieldKind::Output;
    if (name.find("_P_") != std::string::npos) return FieldKind::Parameter;
    return std::nullopt;
}

// "double" -> Double, "double[8]" -> DoubleArray of 8, as fieldTypeName() writes them.
bool parseType(const std::string& text, FieldType& type, std::size_t& count) {
    static const std::map<std::string, std::pair<FieldType, std::size_t>> names = {
        {"bool", {FieldType::Bool, 1}},       {"int32", {FieldType::Int32, 1}},
        {"int64", {FieldType::Int64, 1}},     {"double", {FieldType::Double, 1}},
        {"vector3", {FieldType::Vector3, 3}}, {"quaternion", {FieldType::Quaternion, 4}},
        {"enum", {FieldType::Enum, 1}},
    };
    if (auto it = names.find(text); it != names.end()) {
        std::tie(type, count) = it->second;
        return true;
    }
    if (text.starts_with("double[") && text.ends_with("]")) {
        const char* first = text.data() + 7;
        const char* last = text.data() + text.size() - 1;
        auto [ptr, ec] = std::from_chars(first, last, count);
        if (ec != std::errc() || ptr != last || count == 0 || count > 100000) return false;
        type = FieldType::DoubleArray;
        return true;
    }
    return false;
}

void readField(const std::string& name, const py::handle& spec, ScriptField& field) {
    auto fail = [&](const std::string& why) { throw DeclarationError{name, why}; };
    if (!py::isinstance<py::dict>(spec)) fail("expected a dict like {\"type\": \"double\"}");
    const py::dict d = py::reinterpret_borrow<py::dict>(spec);
    static const char* known[] = {"type",  "unit",  "description", "min", "max",
                                  "state", "names", "default",     "kind"};
    for (const auto& item : d) {
        const std::string key = py::str(item.first);
        if (std::find(std::begin(known), std::end(known), key) == std::end(known)) {
            fail("unknown key \"" + key +
                 "\" (expected type, unit, description, min, max, state, names, default)");
        }
    }
    field.name = name;
    const auto kind = kindOfName(name);
    if (!kind) fail("a field name says its kind: Prefix_U_Name, Prefix_Y_Name or Prefix_P_Name");
    field.meta.kind = *kind;
    if (!d.contains("type")) fail("missing \"type\"");
    const std::string type = py::str(d["type"]);
    if (!parseType(type, field.type, field.count)) {
        fail("unknown type \"" + type +
             "\" (expected bool, int32, int64, double, vector3, quaternion, double[N], enum)");
    }
    if (d.contains("kind")) {
        const std::string k = py::str(d["kind"]);
        if (k != fieldKindName(*kind)) fail("kind \"" + k + "\" does not match the name's");
    }
    if (d.contains("unit")) field.meta.unit = py::str(d["unit"]);
    if (d.contains("description")) field.meta.description = py::str(d["description"]);
    try {
        if (d.contains("min")) field.meta.min = d["min"].cast<double>();
        if (d.contains("max")) field.meta.max = d["max"].cast<double>();
        if (d.contains("state")) field.meta.state = d["state"].cast<bool>();
    } catch (const py::cast_error&) {
        fail("min and max must be numbers, state true or false");
    }
    if (field.type == FieldType::Enum) {
        if (!d.contains("names")) fail("an enum needs \"names\": [\"First\", ...]");
        for (const auto& n : d["names"]) field.meta.enumNames.push_back(py::str(n));
        if (field.meta.enumNames.empty()) fail("an enum needs at least one name");
        field.meta.min = 0;
        field.meta.max = static_cast<double>(field.meta.enumNames.size() - 1);
    } else if (d.contains("names")) {
        fail("\"names\" is for an enum");
    }
    // Defaults: zero, the identity quaternion, or the declared value.
    field.initial.assign(field.count, 0.0);
    if (field.type == FieldType::Quaternion) field.initial[3] = 1.0;
    if (d.contains("default")) {
        try {
            const py::object value = d["default"];
            if (field.count == 1) {
                field.initial[0] = value.cast<double>();
            } else {
                const auto items = value.cast<std::vector<double>>();
                if (items.size() != field.count) {
                    fail("default has " + std::to_string(items.size()) + " elements, the type " +
                         std::to_string(field.count));
                }
                field.initial = items;
            }
        } catch (const py::cast_error&) {
            fail("default must be a number (or a list of " + std::to_string(field.count) + ")");
        }
    }
}

void readDeclarationOrThrow(const py::module_& module, ScriptDeclaration& out) {
    if (!py::hasattr(module, "FIELDS") || !py::isinstance<py::dict>(module.attr("FIELDS"))) {
        throw DeclarationError{"FIELDS", "the script declares no FIELDS = {\"Name\": {...}, ...}"};
    }
    std::map<std::string, FieldKind> kinds;
    for (const auto& item : module.attr("FIELDS").cast<py::dict>()) {
        ScriptField field;
        readField(py::str(item.first), item.second, field);
        kinds[field.name] = field.meta.kind;
        out.fields.push_back(std::move(field));
    }
    if (py::hasattr(module, "DEPENDS")) {
        for (const auto& item : module.attr("DEPENDS").cast<py::dict>()) {
            DeclaredDependency dependency{py::str(item.first), {}};
            auto it = kinds.find(dependency.output);
            if (it == kinds.end() || it->second != FieldKind::Output) {
                throw DeclarationError{dependency.output, "DEPENDS names " + dependency.output +
                                                              ", which is not an output in FIELDS"};
            }
            for (const auto& source : item.second) {
                const std::string name = py::str(source);
                if (!kinds.count(name)) {
                    throw DeclarationError{dependency.output,
                                           "DEPENDS[\"" + dependency.output + "\"] names " + name +
                                               ", which FIELDS does not declare"};
                }
                dependency.sources.push_back(name);
            }
            out.dependencies.push_back(std::move(dependency));
        }
    }
    if (!py::hasattr(module, "ENTRY_POINTS") ||
        !py::isinstance<py::dict>(module.attr("ENTRY_POINTS"))) {
        throw DeclarationError{"ENTRY_POINTS",
                               "the script declares no ENTRY_POINTS = {\"Step\": step, ...}"};
    }
    for (const auto& item : module.attr("ENTRY_POINTS").cast<py::dict>()) {
        ScriptEntryPoint entry{py::str(item.first), {}};
        py::object function = py::reinterpret_borrow<py::object>(item.second);
        if (py::isinstance<py::tuple>(function)) {
            auto pair = function.cast<py::tuple>();
            if (pair.size() != 2) {
                throw DeclarationError{entry.name, "expected a function or (function, text)"};
            }
            entry.description = py::str(pair[1]);
            function = pair[0];
        }
        if (!PyCallable_Check(function.ptr())) {
            throw DeclarationError{entry.name,
                                   "ENTRY_POINTS[\"" + entry.name + "\"] is not a function"};
        }
        if (entry.description.empty()) {
            const py::object doc = function.attr("__doc__");
            entry.description = doc.is_none() ? entry.name : std::string(py::str(doc));
            entry.description = entry.description.substr(0, entry.description.find('\n'));
        }
        out.entryPoints.push_back(std::move(entry));
    }
    if (out.entryPoints.empty()) throw DeclarationError{"ENTRY_POINTS", "no entry point"};
}

}  // namespace

std::string ScriptDeclaration::signature() const {
    std::ostringstream s;
    s.precision(17);
    for (const ScriptField& f : fields) {
        s << f.name << ' ' << fieldTypeName(f.type, f.count) << ' ' << f.meta.unit << ' '
          << f.meta.min << ' ' << f.meta.max << ' ' << f.meta.state;
        for (const std::string& n : f.meta.enumNames) s << ' ' << n;
        s << '\n';
    }
    for (const DeclaredDependency& d : dependencies) {
        s << d.output << " <-";
        for (const std::string& source : d.sources) s << ' ' << source;
        s << '\n';
    }
    for (const ScriptEntryPoint& e : entryPoints) s << "entry " << e.name << '\n';
    return s.str();
}

bool readDeclaration(const py::module_& module, const std::string& path, const std::string& source,
                     ScriptDeclaration& out, std::string& error) {
    out = {};
    try {
        readDeclarationOrThrow(module, out);
        return true;
    } catch (const DeclarationError& e) {
        int line = 0;
        try {
            line = scriptSupport().attr("declaration_line")(py::bytes(source), e.name).cast<int>();
        } catch (const py::error_already_set&) {
        }
        error = path + ":" + std::to_string(line) + ": " + e.name + ": " + e.message;
    } catch (const py::error_already_set& e) {
        error = path + ": the declaration cannot be read: " + e.what();
    } catch (const py::cast_error& e) {
        error = path + ": the declaration cannot be read: " + e.what();
    }
    return false;
}

}  // namespace leme::python
