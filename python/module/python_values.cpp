#include "python/module/python_values.h"

#include <pybind11/numpy.h>

#include <cstring>

#include "kernel/field_string.h"
#include "kernel/literal.h"

namespace py = pybind11;

namespace leme::python {

namespace {

template <typename T>
T elementAs(const Field& field, std::size_t element) {
    T value;
    std::memcpy(&value, field.effectiveElement(element), sizeof(T));
    return value;
}

py::object scalar(const Field& field, std::size_t element) {
    switch (field.elementKind()) {
        case ElementKind::Bool:
            return py::bool_(elementAs<bool>(field, element));
        case ElementKind::Int32: {
            const auto value = elementAs<std::int32_t>(field, element);
            const auto& names = field.meta().enumNames;
            if (field.type() == FieldType::Enum && value >= 0 &&
                static_cast<std::size_t>(value) < names.size()) {
                return py::str(names[static_cast<std::size_t>(value)]);
            }
            return py::int_(value);
        }
        case ElementKind::Int64:
            return py::int_(elementAs<std::int64_t>(field, element));
        case ElementKind::Double:
            return py::float_(elementAs<double>(field, element));
        case ElementKind::Text: {
            FieldString text;
            std::memcpy(static_cast<void*>(&text), field.effectiveElement(element), sizeof(text));
            return py::str(text.str());
        }
    }
    return py::none();
}

std::string number(const py::handle& value) {
    if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(value)) return py::str(value);
    try {
        return formatDouble(value.cast<double>());  // shortest round trip: the same bits
    } catch (const py::cast_error&) {
        throw py::type_error("expected a number, got " + std::string(py::str(py::repr(value))));
    }
}

}  // namespace

py::object fieldValue(const Field& field, std::optional<std::size_t> element) {
    if (element || field.count() == 1) return scalar(field, element.value_or(0));
    py::array_t<double> values(static_cast<py::ssize_t>(field.count()));
    auto out = values.mutable_unchecked<1>();
    for (std::size_t i = 0; i < field.count(); ++i) {
        out(static_cast<py::ssize_t>(i)) = field.elementAsDouble(i);
    }
    return values;
}

std::string literalText(const Field& field, const py::handle& value) {
    if (py::isinstance<py::str>(value)) {
        const std::string text = value.cast<std::string>();
        return field.type() == FieldType::String ? quoteString(text) : text;  // enum names bare
    }
    if (py::isinstance<py::bool_>(value) || py::isinstance<py::int_>(value) ||
        py::isinstance<py::float_>(value)) {
        return number(value);
    }
    if (py::hasattr(value, "__len__") && !py::isinstance<py::dict>(value)) {
        std::string text = "[";
        bool first = true;
        for (const auto& item : py::reinterpret_borrow<py::iterable>(value)) {
            text += (first ? "" : ",") + number(item);
            first = false;
        }
        return text + "]";
    }
    return number(value);  // numpy scalars and anything float() takes
}

}  // namespace leme::python
