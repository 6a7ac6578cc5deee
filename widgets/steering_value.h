#pragma once

// The values a steering widget produces, described without any kernel type: the application
// translates a field's metadata (type, element count, unit) into a ValueDescription and asks the
// WidgetFactory which widgets can steer it.

#include <QList>
#include <QMetaType>
#include <QString>
#include <QStringList>
#include <array>

namespace leme::widgets {

/// A 3-vector in doubles: widgets keep full precision (a Sun position is 1.5e11 m).
using Vec3 = std::array<double, 3>;

/// A quaternion stored x, y, z, w (scalar last), the order the kernel stores Eigen quaternions.
using Quat = std::array<double, 4>;

enum class ValueKind { Bool, Integer, Double, Vector3, Quaternion, DoubleArray };

QString toString(ValueKind kind);

/// What a field holds: its kind, element count and physical dimension ("L", "M L^2 T^-2", "1").
struct ValueDescription {
    ValueKind kind = ValueKind::Double;
    int size = 1;
    QString unitDimension;
};

/// One shape of value a widget type can steer. size 0 accepts any element count;
/// an empty unitDimensions list accepts any dimension.
struct ValueSignature {
    ValueKind kind = ValueKind::Double;
    int size = 1;
    QStringList unitDimensions;
};

/// Dimension strings used by the built-in widgets (SI base-dimension exponents).
namespace dimension {
inline const QString kDimensionless = QStringLiteral("1");
inline const QString kLength = QStringLiteral("L");
inline const QString kTorque = QStringLiteral("M L^2 T^-2");
}  // namespace dimension

/// Whitespace-insensitive comparison form of a dimension string ("M  L^2 T^-2" == "M L^2 T^-2").
QString normalisedDimension(const QString& dimension);

/// Whether the signature accepts the value; when it does not, *reason says why.
bool accepts(const ValueSignature& signature, const ValueDescription& value,
             QString* reason = nullptr);

}  // namespace leme::widgets

Q_DECLARE_METATYPE(leme::widgets::Vec3)
Q_DECLARE_METATYPE(leme::widgets::Quat)
