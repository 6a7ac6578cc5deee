#include "steering_value.h"

namespace leme::widgets {

QString toString(ValueKind kind) {
    switch (kind) {
        case ValueKind::Bool:
            return QStringLiteral("bool");
        case ValueKind::Integer:
            return QStringLiteral("integer");
        case ValueKind::Double:
            return QStringLiteral("double");
        case ValueKind::Vector3:
            return QStringLiteral("vector3");
        case ValueKind::Quaternion:
            return QStringLiteral("quaternion");
        case ValueKind::DoubleArray:
            return QStringLiteral("double array");
    }
    return QStringLiteral("unknown");
}

QString normalisedDimension(const QString& dimension) { return dimension.simplified(); }

bool accepts(const ValueSignature& signature, const ValueDescription& value, QString* reason) {
    auto refuse = [reason](const QString& why) {
        if (reason != nullptr) *reason = why;
        return false;
    };
    if (signature.kind != value.kind)
        return refuse(QStringLiteral("needs a %1, the value is a %2")
                          .arg(toString(signature.kind), toString(value.kind)));
    if (signature.size != 0 && signature.size != value.size)
        return refuse(QStringLiteral("needs %1 elements, the value has %2")
                          .arg(signature.size)
                          .arg(value.size));
    if (!signature.unitDimensions.isEmpty()) {
        const QString wanted = normalisedDimension(value.unitDimension);
        bool found = false;
        for (const QString& dimension : signature.unitDimensions)
            found = found || normalisedDimension(dimension) == wanted;
        if (!found)
            return refuse(QStringLiteral("needs dimension %1, the value has '%2'")
                              .arg(signature.unitDimensions.join(QStringLiteral(" or ")),
                                   value.unitDimension));
    }
    return true;
}

}  // namespace leme::widgets
