#pragma once
// The types a published field can have, and the metadata that describes it.

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace leme {

enum class FieldType { Bool, Int32, Int64, Double, Vector3, Quaternion, DoubleArray, Enum, String };

// How one element is stored in the model's memory.
// Text: one FieldString (kernel/field_string.h), fixed capacity.
enum class ElementKind { Bool, Int32, Int64, Double, Text };

// Input (_U_), output (_Y_) or parameter (_P_), as the thesis names its fields.
enum class FieldKind { Input, Output, Parameter };

struct FieldMeta {
    std::string unit;  // SI; empty when dimensionless
    std::string description;
    FieldKind kind = FieldKind::Parameter;
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool state = false;                  // part of the model state (goes into snapshots)
    std::vector<std::string> enumNames;  // for FieldType::Enum: names of values 0..n-1
    // The owner's rule of the moment: a non-empty answer refuses set and force with that reason
    // (a serial device cannot change while its port is open).
    std::function<std::string()> refusal;
};

ElementKind elementKindOf(FieldType type);
std::size_t elementSize(ElementKind kind);
const char* fieldKindName(FieldKind kind);
// "bool", "int32", "int64", "double", "vector3", "quaternion", "double[N]", "enum", "string"
std::string fieldTypeName(FieldType type, std::size_t count);

}  // namespace leme
