#pragma once

// The values a steering widget produces, described without any kernel type: the application
// translates a field's metadata (type, element count, unit) into a ValueDescription and asks the
// WidgetFactory which widgets can steer it.

#include <QList>
#include <QMetaType>
#include <QString>
#include <QStringList>
#include <array>
#include <cstddef>
#include <limits>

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

// ------------------------------------------------------------------- the steering contract
//
// What a widget declares to be bound to a field (docs/widgets.md, "Writing a widget"). The
// application binds through Qt's meta-object system only, so a new widget needs no change
// outside widgets/:
//
//   Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue
//              NOTIFY steeringValueChanged USER true)
//       Required. The value as numbers, in the field's element order: a scalar is 1 number,
//       a bool 0 or 1, a Vec3 x, y, z, a Quat x, y, z, w, OrbitalElements a, e, i, RAAN,
//       argument of perigee, mean anomaly. The WRITE behaves as setValue(): it never emits and
//       is ignored while the user drags; a list of the wrong length is ignored. The NOTIFY
//       signal (one QList<double> argument, the new value) is emitted, after the value
//       changed, for each change the user makes, never for a WRITE.
//   Q_PROPERTY(bool dragging READ isDragging)
//       Optional (absent: never dragging). True from the press to the release of a gesture.
//       While it is true the binding sends at most one command per frame and the commands are
//       one gesture (one undo entry); it does not show live values.
//   Q_SIGNAL void editingFinished()
//       Optional. The end of an edit (release, committed field): the binding makes sure the
//       final value was sent and closes the gesture. A widget whose every change is final (a
//       toggle) needs none.
//   Q_PROPERTY(leme::widgets::SteeringField steeringField READ steeringField
//              WRITE setSteeringField)
//       Optional. Written once when bound, before the first value: the field's unit, range,
//       present value and description, for the widget to fit its range, unit or scale.
//
// A widget whose value spans several fields of one model (OrbitalElements) also declares, for
// the factory, `static ModelSignature acceptedModel()`: see ModelSignature.
namespace steering {
inline constexpr char kDraggingProperty[] = "dragging";
inline constexpr char kFieldProperty[] = "steeringField";
inline constexpr char kFinishedSignal[] = "editingFinished()";
}  // namespace steering

/// The field a widget is bound to, as the steeringField property receives it.
struct SteeringField {
    QString path;  ///< "BaptaController.Bapta_Y_CommandedAngle"
    QString unit;  ///< as the model writes it: "rad", "m", "N m"; empty: none
    double minimum = -std::numeric_limits<double>::infinity();  ///< declared range (infinite:
    double maximum = std::numeric_limits<double>::infinity();   ///<  unbounded)
    QList<double> value;  ///< the present value, as steeringValue orders it
    QString description;
    bool isBounded() const {
        return minimum > -std::numeric_limits<double>::infinity() &&
               maximum < std::numeric_limits<double>::infinity() && minimum < maximum;
    }
    bool operator==(const SteeringField&) const = default;
};

/// One element of a value spread over several fields of one model: the field whose name is one
/// of `names`, or ends with "_" and one of them ("SCDyn_P_SemiMajorAxis" for "SemiMajorAxis"),
/// taking the first name that matches exactly one field of the model; it must fit `accepted`.
struct ElementSignature {
    QStringList names;
    ValueSignature accepted;
};

/// A model a widget steers as a whole (OrbitalElements: the six elements of SCDynamics). The
/// steering value is the element fields' values one after the other, in this order. After a
/// change the binding fires the first of `applyEntryPoints` the model has ("UpdateStateVector"),
/// so the model makes its state agree with the new elements. Empty: the widget steers one field.
struct ModelSignature {
    QList<ElementSignature> elements;
    QStringList applyEntryPoints;
    bool isEmpty() const { return elements.isEmpty(); }
};

/// steeringValue helpers: a value as numbers and back (false, `out` untouched, for a list of
/// the wrong length).
inline QList<double> steeringList(double value) { return {value}; }
inline QList<double> steeringList(bool value) { return {value ? 1.0 : 0.0}; }
template <std::size_t N>
QList<double> steeringList(const std::array<double, N>& value) {
    return QList<double>(value.begin(), value.end());
}
template <std::size_t N>
bool fromSteeringList(const QList<double>& list, std::array<double, N>& out) {
    if (list.size() != static_cast<qsizetype>(N)) return false;
    for (std::size_t i = 0; i < N; ++i) out[i] = list[static_cast<qsizetype>(i)];
    return true;
}

}  // namespace leme::widgets

Q_DECLARE_METATYPE(leme::widgets::Vec3)
Q_DECLARE_METATYPE(leme::widgets::Quat)
Q_DECLARE_METATYPE(leme::widgets::SteeringField)
