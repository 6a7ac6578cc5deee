#pragma once
// What a script model's file declares (docs/python.md): its fields (FIELDS), what each output is
// computed from (DEPENDS) and its entry points (ENTRY_POINTS), read from the loaded module.
// The same Python file in a reload must declare the same fields and entry points: they are
// published once, when the scenario is built.

#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/field_type.h"
#include "kernel/model.h"

namespace leme::python {

struct ScriptField {
    std::string name;
    FieldType type = FieldType::Double;
    std::size_t count = 1;
    FieldMeta meta;
    std::vector<double> initial;  // one per element (bool, integers and enumerations as numbers)
};

struct ScriptEntryPoint {
    std::string name;
    std::string description;
};

struct ScriptDeclaration {
    std::vector<ScriptField> fields;
    std::vector<DeclaredDependency> dependencies;
    std::vector<ScriptEntryPoint> entryPoints;

    // Everything a reload must keep (names, types, sizes, units, kinds, ranges, state flags,
    // enumeration names, entry point names), as one text to compare.
    std::string signature() const;
};

// Reads the declaration from `module` (with the GIL). On error returns false with `error` as
// "file:line: FIELDS["Name"]: why", the line being where the name first appears in `source`.
bool readDeclaration(const pybind11::module_& module, const std::string& path,
                     const std::string& source, ScriptDeclaration& out, std::string& error);

}  // namespace leme::python
