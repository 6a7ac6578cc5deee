#include "kernel/field_type.h"

#include <cstdint>

#include "kernel/field_string.h"

namespace leme {

ElementKind elementKindOf(FieldType type) {
    switch (type) {
        case FieldType::Bool:
            return ElementKind::Bool;
        case FieldType::Int32:
        case FieldType::Enum:
            return ElementKind::Int32;
        case FieldType::Int64:
            return ElementKind::Int64;
        case FieldType::Double:
        case FieldType::Vector3:
        case FieldType::Quaternion:
        case FieldType::DoubleArray:
            return ElementKind::Double;
        case FieldType::String:
            return ElementKind::Text;
    }
    return ElementKind::Double;
}

std::size_t elementSize(ElementKind kind) {
    switch (kind) {
        case ElementKind::Bool:
            return sizeof(bool);
        case ElementKind::Int32:
            return sizeof(std::int32_t);
        case ElementKind::Int64:
            return sizeof(std::int64_t);
        case ElementKind::Double:
            return sizeof(double);
        case ElementKind::Text:
            return sizeof(FieldString);
    }
    return sizeof(double);
}

const char* fieldKindName(FieldKind kind) {
    switch (kind) {
        case FieldKind::Input:
            return "input";
        case FieldKind::Output:
            return "output";
        case FieldKind::Parameter:
            return "parameter";
    }
    return "parameter";
}

std::string fieldTypeName(FieldType type, std::size_t count) {
    switch (type) {
        case FieldType::Bool:
            return "bool";
        case FieldType::Int32:
            return "int32";
        case FieldType::Int64:
            return "int64";
        case FieldType::Double:
            return "double";
        case FieldType::Vector3:
            return "vector3";
        case FieldType::Quaternion:
            return "quaternion";
        case FieldType::DoubleArray:
            return "double[" + std::to_string(count) + "]";
        case FieldType::Enum:
            return "enum";
        case FieldType::String:
            return "string";
    }
    return "double";
}

}  // namespace leme
