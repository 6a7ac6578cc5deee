#pragma once
// Between a field and Python (the `leme` module): a field's value as what fits it in Python
// (bool, int, float, str, a numpy array), and a Python value as the command text every front end
// sends ("true", "3", "0.1", "[1,2,3]", an enumeration name, a quoted string).

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "kernel/field.h"

namespace leme::python {

// What readers see (forced values where forced); one element when `element` is given.
pybind11::object fieldValue(const Field& field, std::optional<std::size_t> element);

// The literal text of `value` for `field`; throws pybind11::type_error for what cannot be one.
std::string literalText(const Field& field, const pybind11::handle& value);

}  // namespace leme::python
