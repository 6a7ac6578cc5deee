#include "widget_factory.h"

#include <algorithm>

#include "analemma_widget.h"
#include "irradiance_widget.h"
#include "knob_widget.h"
#include "orbital_elements_widget.h"
#include "quaternion_widget.h"
#include "slider_widget.h"
#include "toggle_widget.h"
#include "torque_pad_widget.h"
#include "vector3d_widget.h"

namespace leme::widgets {

namespace {

template <typename Widget>
WidgetType builtin(const QString& name, const QString& description) {
    WidgetType type{name, description, Widget::acceptedValues(),
                    [](QWidget* parent) -> QWidget* { return new Widget(parent); }};
    if constexpr (requires { Widget::acceptedModel(); }) type.model = Widget::acceptedModel();
    return type;
}

}  // namespace

WidgetFactory WidgetFactory::withBuiltinWidgets() {
    WidgetFactory factory;
    factory.registerType(builtin<Vector3DWidget>(
        QStringLiteral("Vector3D"), QStringLiteral("Direction on a sphere, scaled magnitude")));
    factory.registerType(builtin<QuaternionWidget>(
        QStringLiteral("Quaternion"), QStringLiteral("Trackball attitude, Euler 3-2-1 entry")));
    factory.registerType(builtin<OrbitalElementsWidget>(QStringLiteral("OrbitalElements"),
                                                        QStringLiteral("Six Keplerian elements")));
    factory.registerType(builtin<AnalemmaWidget>(
        QStringLiteral("Analemma"), QStringLiteral("Sun position from a date on the analemma")));
    factory.registerType(builtin<IrradianceWidget>(
        QStringLiteral("Irradiance"), QStringLiteral("Sun distance from an irradiance level")));
    factory.registerType(
        builtin<KnobWidget>(QStringLiteral("Knob"), QStringLiteral("Dial with wrap-around")));
    factory.registerType(
        builtin<SliderWidget>(QStringLiteral("Slider"), QStringLiteral("Number in a range")));
    factory.registerType(
        builtin<ToggleWidget>(QStringLiteral("Toggle"), QStringLiteral("Boolean switch")));
    factory.registerType(builtin<TorquePadWidget>(
        QStringLiteral("TorquePad"), QStringLiteral("Perturbation torque by dragging")));
    return factory;
}

void WidgetFactory::registerType(WidgetType type) {
    auto existing = std::find_if(types_.begin(), types_.end(),
                                 [&](const WidgetType& t) { return t.name == type.name; });
    if (existing != types_.end())
        *existing = std::move(type);
    else
        types_.push_back(std::move(type));
}

QStringList WidgetFactory::typeNames() const {
    QStringList names;
    for (const WidgetType& t : types_) names << t.name;
    return names;
}

const WidgetType* WidgetFactory::type(const QString& name) const {
    auto found = std::find_if(types_.begin(), types_.end(),
                              [&](const WidgetType& t) { return t.name == name; });
    return found != types_.end() ? &*found : nullptr;
}

QStringList WidgetFactory::typesFor(const ValueDescription& value) const {
    QStringList names;
    for (const WidgetType& t : types_)
        if (isCompatible(t.name, value)) names << t.name;
    return names;
}

bool WidgetFactory::isCompatible(const QString& typeName, const ValueDescription& value,
                                 QString* reason) const {
    const WidgetType* t = type(typeName);
    if (t == nullptr) {
        if (reason != nullptr) *reason = QStringLiteral("no widget type '%1'").arg(typeName);
        return false;
    }
    QStringList mismatches;
    for (const ValueSignature& signature : t->accepted) {
        QString why;
        if (accepts(signature, value, &why)) return true;
        mismatches << why;
    }
    if (reason != nullptr)
        *reason = QStringLiteral("%1 %2").arg(typeName, mismatches.join(QStringLiteral("; or ")));
    return false;
}

QWidget* WidgetFactory::create(const QString& typeName, QWidget* parent) const {
    const WidgetType* t = type(typeName);
    return t != nullptr && t->create ? t->create(parent) : nullptr;
}

}  // namespace leme::widgets
