#include "app/gui/binding/field_binding.h"

#include <QWidget>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>

#include "app/gui/simulation_worker.h"
#include "app/gui/steering/steering_controller.h"
#include "kernel/field.h"
#include "kernel/simulator.h"
#include "views/simulation_frame.h"
// The widgets library uses Qt's keywords; this target is built with QT_NO_KEYWORDS.
#ifndef signals
#define signals Q_SIGNALS
#define slots Q_SLOTS
#define emit Q_EMIT
#define LEME_BINDING_KEYWORDS
#endif
#include "widgets/analemma_widget.h"
#include "widgets/irradiance_widget.h"
#include "widgets/knob_widget.h"
#include "widgets/quaternion_widget.h"
#include "widgets/slider_widget.h"
#include "widgets/toggle_widget.h"
#include "widgets/torque_pad_widget.h"
#include "widgets/vector3d_widget.h"
#include "widgets/widget_factory.h"
#ifdef LEME_BINDING_KEYWORDS
#undef signals
#undef slots
#undef emit
#undef LEME_BINDING_KEYWORDS
#endif

namespace leme::gui::binding {

namespace {

using Values = std::vector<double>;

Values toValues(double v) { return {v}; }
Values toValues(bool v) { return {v ? 1.0 : 0.0}; }
template <std::size_t N>
Values toValues(const std::array<double, N>& v) {
    return Values(v.begin(), v.end());
}

template <typename V>
V fromValues(const Values& values) {
    if constexpr (std::is_same_v<V, double>) {
        return values.empty() ? 0.0 : values[0];
    } else if constexpr (std::is_same_v<V, bool>) {
        return !values.empty() && values[0] != 0.0;
    } else {
        V out{};
        for (std::size_t i = 0; i < out.size() && i < values.size(); ++i) out[i] = values[i];
        return out;
    }
}

// Base dimensions of the units the models use (prefixes are ignored: a dimension, not a scale).
const std::map<std::string, std::map<std::string, int>>& unitTable() {
    static const std::map<std::string, std::map<std::string, int>> table = {
        {"m", {{"L", 1}}},
        {"AU", {{"L", 1}}},
        {"km", {{"L", 1}}},
        {"kg", {{"M", 1}}},
        {"s", {{"T", 1}}},
        {"year", {{"T", 1}}},
        {"A", {{"I", 1}}},
        {"mA", {{"I", 1}}},
        {"K", {{"Th", 1}}},
        {"rad", {}},
        {"deg", {}},
        {"-", {}},
        {"1", {}},
        {"N", {{"M", 1}, {"L", 1}, {"T", -2}}},
        {"J", {{"M", 1}, {"L", 2}, {"T", -2}}},
        {"W", {{"M", 1}, {"L", 2}, {"T", -3}}},
        {"V", {{"M", 1}, {"L", 2}, {"T", -3}, {"I", -1}}},
        {"T", {{"M", 1}, {"T", -2}, {"I", -1}}},
    };
    return table;
}

}  // namespace

QString unitDimension(const std::string& unit) {
    std::map<std::string, int> exponents;
    int sign = 1;
    std::string token;
    bool known = true;
    auto flush = [&] {
        if (token.empty()) return;
        int power = 1;
        std::string symbol = token;
        if (const auto caret = token.find('^'); caret != std::string::npos) {
            symbol = token.substr(0, caret);
            try {
                power = std::stoi(token.substr(caret + 1));
            } catch (...) {
                known = false;
            }
        }
        const auto it = unitTable().find(symbol);
        if (it == unitTable().end()) {
            known = false;
        } else {
            for (const auto& [base, e] : it->second) exponents[base] += sign * power * e;
        }
        token.clear();
    };
    for (char c : unit) {
        if (c == ' ' || c == '*' || c == '.') {
            flush();
        } else if (c == '/') {
            flush();
            sign = -1;
        } else {
            token += c;
        }
    }
    flush();
    if (!known) return QString::fromStdString(unit);
    QStringList parts;
    for (const char* base : {"M", "L", "T", "I", "Th"}) {
        const auto it = exponents.find(base);
        if (it == exponents.end() || it->second == 0) continue;
        parts << (it->second == 1
                      ? QString::fromLatin1(base)
                      : QStringLiteral("%1^%2").arg(QLatin1String(base)).arg(it->second));
    }
    return parts.isEmpty() ? widgets::dimension::kDimensionless : parts.join(QLatin1Char(' '));
}

widgets::ValueDescription describeField(const Field& field) {
    widgets::ValueDescription d;
    d.size = static_cast<int>(field.count());
    d.unitDimension = unitDimension(field.meta().unit);
    switch (field.type()) {
        case FieldType::Bool:
            d.kind = widgets::ValueKind::Bool;
            break;
        case FieldType::Int32:
        case FieldType::Int64:
        case FieldType::Enum:
            d.kind = widgets::ValueKind::Integer;
            break;
        case FieldType::Double:
            d.kind = widgets::ValueKind::Double;
            break;
        case FieldType::Vector3:
            d.kind = widgets::ValueKind::Vector3;
            break;
        case FieldType::Quaternion:
            d.kind = widgets::ValueKind::Quaternion;
            break;
        case FieldType::DoubleArray:
            d.kind = widgets::ValueKind::DoubleArray;
            break;
        case FieldType::String:
            // The steering widgets show numbers; no widget accepts a value of no elements.
            d.size = 0;
            break;
    }
    return d;
}

// ------------------------------------------------------------------------------- BindingSpec

QVariantMap BindingSpec::toVariant() const {
    QVariantMap map;
    map[QStringLiteral("field")] = fieldPath;
    map[QStringLiteral("widget")] = widgetType;
    map[QStringLiteral("force")] = force;
    map[QStringLiteral("adapter")] = useAdapter;
    map[QStringLiteral("scale")] = scale;
    map[QStringLiteral("bias")] = bias;
    if (min) map[QStringLiteral("min")] = *min;
    if (max) map[QStringLiteral("max")] = *max;
    map[QStringLiteral("threshold")] = threshold;
    map[QStringLiteral("trigger")] = trigger;
    return map;
}

BindingSpec BindingSpec::fromVariant(const QVariantMap& map) {
    BindingSpec s;
    s.fieldPath = map.value(QStringLiteral("field")).toString();
    s.widgetType = map.value(QStringLiteral("widget")).toString();
    s.force = map.value(QStringLiteral("force")).toBool();
    s.useAdapter = map.value(QStringLiteral("adapter")).toBool();
    s.scale = map.value(QStringLiteral("scale"), 1.0).toDouble();
    s.bias = map.value(QStringLiteral("bias"), 0.0).toDouble();
    if (map.contains(QStringLiteral("min"))) s.min = map.value(QStringLiteral("min")).toDouble();
    if (map.contains(QStringLiteral("max"))) s.max = map.value(QStringLiteral("max")).toDouble();
    s.threshold = map.value(QStringLiteral("threshold"), 0.0).toDouble();
    s.trigger = map.value(QStringLiteral("trigger")).toString();
    return s;
}

// ------------------------------------------------------------------------------- FieldBinding

FieldBinding::FieldBinding(SimulationWorker& worker, SteeringController& steering,
                           BindingSpec spec, QObject* owner)
    : QObject(owner), worker_(worker), steering_(steering), spec_(std::move(spec)) {}

FieldBinding::~FieldBinding() = default;

FieldBinding* FieldBinding::create(SimulationWorker& worker, SteeringController& steering,
                                   const widgets::WidgetFactory& factory, const BindingSpec& spec,
                                   QWidget* parent, QString* reason, QObject* owner) {
    const Simulator* sim = worker.simulator();
    if (!sim) {
        if (reason) *reason = tr("no scenario is loaded");
        return nullptr;
    }
    const Field* field = sim->findField(spec.fieldPath.toStdString());
    if (!field) {
        if (reason) *reason = tr("no field %1").arg(spec.fieldPath);
        return nullptr;
    }
    const widgets::ValueDescription value = describeField(*field);
    QString why;
    if (!factory.isCompatible(spec.widgetType, value, &why)) {
        if (reason) *reason = why;
        return nullptr;
    }
    std::size_t index = 0;
    const views::FrameLayout& layout = worker.layout();
    while (index < layout.fieldCount() && &layout.field(index) != field) ++index;
    if (index == layout.fieldCount()) {
        if (reason) *reason = tr("the field %1 is not in the frames").arg(spec.fieldPath);
        return nullptr;
    }

    auto* binding = new FieldBinding(worker, steering, spec, owner);
    binding->fieldIndex_ = index;
    binding->elementCount_ = field->count();
    binding->kind_ = value.kind;
    QWidget* widget = factory.create(spec.widgetType, parent);
    if (!widget || !binding->wire(widget, reason)) {
        delete widget;
        delete binding;
        return nullptr;
    }
    binding->widget_ = widget;
    binding->target_ = field->path();
    binding->configureWidget(*field);

    if (spec.useAdapter) {
        static int counter = 0;
        std::string name = "Bind";
        for (char c : field->path()) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
        name += "_" + std::to_string(++counter);
        AdapterSpec adapter;
        adapter.name = name;
        adapter.target = field->path();
        adapter.scale = spec.scale;
        adapter.bias = spec.bias;
        adapter.min = spec.min;
        adapter.max = spec.max;
        adapter.threshold = spec.threshold;
        adapter.trigger = spec.trigger.toStdString();
        binding->adapterName_ = name;
        binding->target_ = "@" + name;
        binding->adapterReady_ = false;
        // Commands are queued in order behind this task, so the adapter exists before them.
        worker.runTask([adapter](Simulator& s) { return s.addAdapter(adapter); },
                       [self = QPointer<FieldBinding>(binding)](const Result& r) {
                           if (!self) return;
                           self->adapterReady_ = true;
                           if (!r) {
                               Q_EMIT self->answered(false, QString::fromStdString(r.message));
                           }
                       });
    }
    // The widget leaves with its binding and the binding with its widget.
    connect(widget, &QObject::destroyed, binding, &QObject::deleteLater);
    connect(&worker, &SimulationWorker::frameReady, binding, &FieldBinding::onFrame);
    binding->onFrame(worker.frame());
    return binding;
}

bool FieldBinding::wire(QWidget* widget, QString* reason) {
    auto bind = [this]<typename W, typename V>(W* w, V*) {
        connect(w, &W::valueChanged, this, [this](const V& v) { onUserValue(toValues(v)); });
        if constexpr (requires { &W::editingFinished; }) {
            connect(w, &W::editingFinished, this,
                    [this, w] { onUserFinished(toValues(w->value())); });
        }
        show_ = [w](const Values& v) { w->setValue(fromValues<V>(v)); };
        if constexpr (requires { w->isDragging(); }) {
            dragging_ = [w] { return w->isDragging(); };
        } else {
            dragging_ = [] { return false; };
        }
    };
    if (auto* w = qobject_cast<widgets::Vector3DWidget*>(widget)) {
        bind(w, static_cast<widgets::Vec3*>(nullptr));
    } else if (auto* w2 = qobject_cast<widgets::TorquePadWidget*>(widget)) {
        bind(w2, static_cast<widgets::Vec3*>(nullptr));
    } else if (auto* w3 = qobject_cast<widgets::AnalemmaWidget*>(widget)) {
        bind(w3, static_cast<widgets::Vec3*>(nullptr));
    } else if (auto* w4 = qobject_cast<widgets::KnobWidget*>(widget)) {
        bind(w4, static_cast<double*>(nullptr));
    } else if (auto* w5 = qobject_cast<widgets::SliderWidget*>(widget)) {
        bind(w5, static_cast<double*>(nullptr));
    } else if (auto* w6 = qobject_cast<widgets::IrradianceWidget*>(widget)) {
        bind(w6, static_cast<double*>(nullptr));
    } else if (auto* w7 = qobject_cast<widgets::QuaternionWidget*>(widget)) {
        bind(w7, static_cast<widgets::Quat*>(nullptr));
    } else if (auto* w8 = qobject_cast<widgets::ToggleWidget*>(widget)) {
        bind(w8, static_cast<bool*>(nullptr));
    } else {
        if (reason) *reason = tr("the widget %1 cannot be bound yet").arg(spec_.widgetType);
        return false;
    }
    return true;
}

void FieldBinding::configureWidget(const Field& field) {
    const FieldMeta& meta = field.meta();
    const QString unit = QString::fromStdString(meta.unit);
    const bool bounded = std::isfinite(meta.min) && std::isfinite(meta.max) && meta.min < meta.max;
    if (auto* knob = qobject_cast<widgets::KnobWidget*>(widget_)) {
        if (meta.unit == "rad") {
            knob->setRange(0.0, 2.0 * std::numbers::pi);
            knob->setSingleStep(0.01);
            knob->setDecimals(3);
        } else if (bounded) {
            knob->setRange(meta.min, meta.max);
            knob->setWrapping(false);
        }
        knob->setUnit(unit);
    } else if (auto* slider = qobject_cast<widgets::SliderWidget*>(widget_)) {
        if (bounded) slider->setRange(meta.min, meta.max);
        slider->setUnit(unit);
    } else if (auto* vector = qobject_cast<widgets::Vector3DWidget*>(widget_)) {
        // A magnitude of 1 is the field's present length (1 AU for the Sun).
        if (auto v = fieldValue(worker_.frame()); v && v->size() == 3) {
            const double length = std::hypot((*v)[0], (*v)[1], (*v)[2]);
            if (length > 0.0) vector->setScale(length, unit);
        }
    }
    widget_->setToolTip(QString::fromStdString(field.path() + " — " + meta.description));
}

std::optional<Values> FieldBinding::fieldValue(const views::SimulationFrame& frame) const {
    const views::FrameLayout& layout = worker_.layout();
    if (!layout.holds(frame) || fieldIndex_ >= layout.fieldCount()) return std::nullopt;
    Values v(elementCount_);
    for (std::size_t i = 0; i < elementCount_; ++i) {
        v[i] = layout.elementAsDouble(frame, fieldIndex_, i);
    }
    if (spec_.useAdapter && spec_.scale != 0.0) {  // show the adapter's input, not its output
        for (double& x : v) x = (x - spec_.bias) / spec_.scale;
    }
    return v;
}

void FieldBinding::onUserValue(const Values& value) {
    if (dragging_ && dragging_()) {
        // One command per frame: send now if none went out since the last frame, else keep it.
        if (sentThisFrame_) {
            pending_ = value;
        } else {
            sendValue(value);
        }
        return;
    }
    // A single edit (a key, the wheel, a typed field): it is final, a gesture of its own.
    pending_.reset();
    gesture_ = 0;
    sendValue(value);
}

void FieldBinding::onUserFinished(const Values& value) {
    pending_.reset();
    const bool justSent = value == lastSent_ && commandsSent_ > 0 && !sentAtSerials_.empty() &&
                          sentAtSerials_.back() == lastSerial_ && inFlight_ > 0;
    if (!justSent) sendValue(value);  // else the very same value has just gone out
    gesture_ = 0;
}

void FieldBinding::onFrame(const views::SimulationFrame& frame) {
    if (frame.serial == lastSerial_) return;
    lastSerial_ = frame.serial;
    sentThisFrame_ = false;
    if (pending_) {
        Values v = std::move(*pending_);
        pending_.reset();
        sendValue(v);
        return;
    }
    if (!widget_ || inFlight_ > 0 || (dragging_ && dragging_())) return;
    if (auto v = fieldValue(frame)) show_(*v);
}

void FieldBinding::sendValue(const Values& value) {
    SteeringCommand command;
    command.action = spec_.force ? SteeringAction::Force : SteeringAction::Set;
    command.target = target_;
    const bool integer = kind_ == widgets::ValueKind::Integer;
    auto text = [&](double x) {
        if (kind_ == widgets::ValueKind::Bool) return std::string(x != 0.0 ? "true" : "false");
        if (integer) return std::to_string(std::llround(x));
        return formatDouble(x);
    };
    command.value.isList = value.size() > 1;
    for (double x : value) command.value.items.push_back(text(x));
    sentThisFrame_ = true;
    ++inFlight_;
    ++commandsSent_;
    sentAtSerials_.push_back(lastSerial_);
    lastSent_ = value;
    Q_EMIT commandSent(command);
    // One gesture from the press to the release (onUserFinished): the drag is one undo entry.
    if (dragging_ && dragging_() && gesture_ == 0) gesture_ = steering_.beginGesture();
    steering_.send(command, gesture_, [self = QPointer<FieldBinding>(this)](const Result& r) {
        if (!self) return;
        --self->inFlight_;
        Q_EMIT self->answered(r.ok, QString::fromStdString(r.message));
    });
}

}  // namespace leme::gui::binding
