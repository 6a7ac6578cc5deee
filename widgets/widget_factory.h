#pragma once

// The thesis's IWidgetFactory (5.4.4): every widget type declares the value shapes it can steer,
// so the application can list, for a field, each widget that fits, and for a widget each
// compatible field; widgets are then created by type name. No kernel type appears here: the
// application describes a field as a ValueDescription.

#include <QList>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <functional>
#include <vector>

#include "steering_value.h"

namespace leme::widgets {

struct WidgetType {
    QString name;  ///< "Vector3D", "Knob", ... unique in a factory
    QString description;
    QList<ValueSignature> accepted;  ///< the single fields it can steer
    std::function<QWidget*(QWidget* parent)> create;
    /// The model it can steer as a whole, one field per element (empty: none).
    ModelSignature model = {};
};

class WidgetFactory {
  public:
    /// An empty factory; see withBuiltinWidgets().
    WidgetFactory() = default;

    /// A factory holding every widget type of this library.
    static WidgetFactory withBuiltinWidgets();

    /// Adds a type; a type of the same name is replaced.
    void registerType(WidgetType type);

    QStringList typeNames() const;
    const WidgetType* type(const QString& name) const;

    /// Every type that can steer `value`, in registration order.
    QStringList typesFor(const ValueDescription& value) const;

    /// Whether `typeName` can steer `value`; when not, *reason says why (unknown type, or each
    /// accepted shape's mismatch).
    bool isCompatible(const QString& typeName, const ValueDescription& value,
                      QString* reason = nullptr) const;

    /// A new widget of that type, or nullptr for an unknown name.
    QWidget* create(const QString& typeName, QWidget* parent = nullptr) const;

  private:
    std::vector<WidgetType> types_;
};

}  // namespace leme::widgets
