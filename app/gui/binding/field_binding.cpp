#include "app/gui/binding/field_binding.h"

#include <QMetaMethod>
#include <QMetaObject>
#include <QWidget>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include "app/gui/simulation_worker.h"
#include "app/gui/steering/steering_controller.h"
#include "kernel/entry_point.h"
#include "kernel/field.h"
#include "kernel/model.h"
#include "kernel/simulator.h"
#include "views/simulation_frame.h"
#include "widgets/widget_factory.h"

namespace leme::gui::binding {

namespace {

using Values = std::vector<double>;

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

namespace {

// A number of a saved binding; text that is not one reads as NaN, which create() refuses.
double savedNumber(const QVariantMap& map, const QString& key, double absent) {
    if (!map.contains(key)) return absent;
    bool ok = false;
    const double value = map.value(key).toDouble(&ok);
    return ok ? value : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

BindingSpec BindingSpec::fromVariant(const QVariantMap& map) {
    BindingSpec s;
    s.fieldPath = map.value(QStringLiteral("field")).toString();
    s.widgetType = map.value(QStringLiteral("widget")).toString();
    s.force = map.value(QStringLiteral("force")).toBool();
    s.useAdapter = map.value(QStringLiteral("adapter")).toBool();
    s.scale = savedNumber(map, QStringLiteral("scale"), 1.0);
    s.bias = savedNumber(map, QStringLiteral("bias"), 0.0);
    if (map.contains(QStringLiteral("min"))) s.min = savedNumber(map, QStringLiteral("min"), 0.0);
    if (map.contains(QStringLiteral("max"))) s.max = savedNumber(map, QStringLiteral("max"), 0.0);
    s.threshold = savedNumber(map, QStringLiteral("threshold"), 0.0);
    s.trigger = map.value(QStringLiteral("trigger")).toString();
    return s;
}

// ------------------------------------------------------------------------------- model targets

namespace {

// The model's own fields named `name` or ending in "_" + name ("SCDyn_P_RAAN" for "RAAN").
std::vector<const Field*> fieldsNamed(const Model& model, const QString& name) {
    const std::string exact = name.toStdString();
    const std::string suffix = "_" + exact;
    std::vector<const Field*> out;
    for (const auto& field : model.fields()) {
        const std::string& n = field->name();
        if (n == exact || (n.size() > suffix.size() &&
                           n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)) {
            out.push_back(field.get());
        }
    }
    return out;
}

}  // namespace

bool resolveElements(const Model& model, const widgets::WidgetType& type,
                     std::vector<const Field*>* fields, QString* reason) {
    auto refuse = [reason](const QString& why) {
        if (reason) *reason = why;
        return false;
    };
    const QString modelPath = QString::fromStdString(model.path());
    if (type.model.isEmpty()) {
        return refuse(
            FieldBinding::tr("%1 steers one field; %2 is a model").arg(type.name, modelPath));
    }
    std::vector<const Field*> found;
    for (const widgets::ElementSignature& element : type.model.elements) {
        const Field* match = nullptr;
        QStringList ambiguous;
        for (const QString& name : element.names) {
            const std::vector<const Field*> candidates = fieldsNamed(model, name);
            if (candidates.size() == 1) {
                match = candidates.front();
                break;
            }
            for (const Field* c : candidates) ambiguous << QString::fromStdString(c->name());
        }
        if (!match && !ambiguous.isEmpty()) {
            return refuse(FieldBinding::tr("%1: the %2 of %3 could be any of %4")
                              .arg(type.name, element.names.value(0), modelPath,
                                   ambiguous.join(QStringLiteral(", "))));
        }
        if (!match) {
            return refuse(
                FieldBinding::tr("%1 needs a field %2 (or ending in _%2) in %3")
                    .arg(type.name, element.names.join(FieldBinding::tr(" or ")), modelPath));
        }
        QString why;
        if (!widgets::accepts(element.accepted, describeField(*match), &why)) {
            return refuse(FieldBinding::tr("%1: %2 %3")
                              .arg(type.name, QString::fromStdString(match->path()), why));
        }
        found.push_back(match);
    }
    if (fields) *fields = std::move(found);
    return true;
}

QStringList typesForModel(const widgets::WidgetFactory& factory, const Model& model) {
    QStringList names;
    for (const QString& name : factory.typeNames()) {
        const widgets::WidgetType* type = factory.type(name);
        if (type && !type->model.isEmpty() && resolveElements(model, *type, nullptr)) names << name;
    }
    return names;
}

QString defaultTrigger(const Model& model, const widgets::WidgetType& type) {
    for (const QString& name : type.model.applyEntryPoints) {
        for (const auto& entry : model.entryPoints()) {
            if (QString::fromStdString(entry->name) == name) {
                return QString::fromStdString(entry->path);
            }
        }
    }
    return {};
}

// ------------------------------------------------------------------------------- FieldBinding

FieldBinding::FieldBinding(SimulationWorker& worker, SteeringController& steering, BindingSpec spec,
                           QObject* owner)
    : QObject(owner), worker_(worker), steering_(steering), spec_(std::move(spec)) {}

FieldBinding::~FieldBinding() = default;

QString FieldBinding::target() const {
    if (model_ || parts_.empty()) return spec_.fieldPath;
    return QString::fromStdString(parts_.front().target);
}

QStringList FieldBinding::targets() const {
    QStringList out;
    for (const Part& p : parts_) out << QString::fromStdString(p.target);
    return out;
}

QStringList FieldBinding::fieldPaths() const {
    QStringList out;
    for (const Part& p : parts_) out << QString::fromStdString(p.path);
    return out;
}

QString FieldBinding::adapterName() const {
    return parts_.empty() ? QString() : QString::fromStdString(parts_.front().adapter);
}

QStringList FieldBinding::adapterNames() const {
    QStringList out;
    for (const Part& p : parts_) {
        if (!p.adapter.empty()) out << QString::fromStdString(p.adapter);
    }
    return out;
}

FieldBinding* FieldBinding::create(SimulationWorker& worker, SteeringController& steering,
                                   const widgets::WidgetFactory& factory, const BindingSpec& spec,
                                   QWidget* parent, QString* reason, QObject* owner) {
    return make(worker, steering, factory, spec, nullptr, parent, reason, owner);
}

FieldBinding* FieldBinding::rebind(SimulationWorker& worker, SteeringController& steering,
                                   const widgets::WidgetFactory& factory, const BindingSpec& spec,
                                   QWidget* widget, QString* reason, QObject* owner) {
    return make(worker, steering, factory, spec, widget, nullptr, reason, owner);
}

FieldBinding* FieldBinding::make(SimulationWorker& worker, SteeringController& steering,
                                 const widgets::WidgetFactory& factory, const BindingSpec& spec,
                                 QWidget* existing, QWidget* parent, QString* reason,
                                 QObject* owner) {
    auto refuse = [reason](const QString& why) -> FieldBinding* {
        if (reason) *reason = why;
        return nullptr;
    };
    const Simulator* sim = worker.simulator();
    if (!sim) return refuse(tr("no scenario is loaded"));
    if (spec.useAdapter) {
        const bool finite = std::isfinite(spec.scale) && std::isfinite(spec.bias) &&
                            std::isfinite(spec.threshold) &&
                            (!spec.min || std::isfinite(*spec.min)) &&
                            (!spec.max || std::isfinite(*spec.max));
        if (!finite)
            return refuse(tr("the adapter's scale, bias, limits and threshold must be numbers"));
        if (spec.scale == 0.0) return refuse(tr("the adapter's scale cannot be 0"));
        if (spec.min && spec.max && *spec.min > *spec.max)
            return refuse(tr("the adapter's minimum is above its maximum"));
        if (spec.threshold < 0.0) return refuse(tr("the adapter's threshold cannot be negative"));
    }

    // One field, or the element fields of a model.
    BindingSpec effective = spec;
    std::vector<const Field*> fields;
    const Model* model = nullptr;
    if (const Field* field = sim->findField(spec.fieldPath.toStdString())) {
        QString why;
        if (!factory.isCompatible(spec.widgetType, describeField(*field), &why)) {
            return refuse(why);
        }
        fields.push_back(field);
    } else if ((model = sim->findModel(spec.fieldPath.toStdString()))) {
        const widgets::WidgetType* type = factory.type(spec.widgetType);
        if (!type) return refuse(tr("no widget type '%1'").arg(spec.widgetType));
        if (!resolveElements(*model, *type, &fields, reason)) return nullptr;
        if (spec.useAdapter && (spec.scale != 1.0 || spec.bias != 0.0 || spec.min || spec.max ||
                                spec.threshold != 0.0)) {
            return refuse(tr("a binding to the fields of %1 takes no scale, bias, limits or "
                             "threshold")
                              .arg(spec.fieldPath));
        }
        if (effective.trigger.isEmpty()) effective.trigger = defaultTrigger(*model, *type);
    } else {
        return refuse(tr("no field %1").arg(spec.fieldPath));
    }
    if ((model || effective.useAdapter) && !effective.trigger.isEmpty() &&
        !sim->findEntryPoint(effective.trigger.toStdString())) {
        return refuse(tr("no entry point %1 to trigger").arg(effective.trigger));
    }

    const views::FrameLayout& layout = worker.layout();
    std::vector<Part> parts;
    std::size_t elements = 0;
    for (const Field* field : fields) {
        std::size_t index = 0;
        while (index < layout.fieldCount() && &layout.field(index) != field) ++index;
        if (index == layout.fieldCount()) {
            return refuse(
                tr("the field %1 is not in the frames").arg(QString::fromStdString(field->path())));
        }
        Part part;
        part.index = index;
        part.count = field->count();
        part.kind = describeField(*field).kind;
        part.path = field->path();
        part.target = field->path();
        parts.push_back(part);
        elements += part.count;
    }

    auto* binding = new FieldBinding(worker, steering, effective, owner);
    binding->parts_ = std::move(parts);
    binding->elementCount_ = elements;
    binding->model_ = model != nullptr;
    QWidget* widget = existing ? existing : factory.create(spec.widgetType, parent);
    if (!widget) {
        delete binding;
        return refuse(tr("no widget type '%1'").arg(spec.widgetType));
    }
    if (!binding->wire(widget, reason)) {
        if (!existing) delete widget;
        delete binding;
        return nullptr;
    }
    binding->widget_ = widget;
    if (model) {
        QStringList names;
        for (const Field* f : fields) names << QString::fromStdString(f->name());
        widget->setToolTip(
            effective.trigger.isEmpty()
                ? tr("%1: %2").arg(spec.fieldPath, names.join(QStringLiteral(", ")))
                : tr("%1: %2, then %3")
                      .arg(spec.fieldPath, names.join(QStringLiteral(", ")), effective.trigger));
    } else {
        binding->configureWidget(*fields.front());
    }

    if (effective.useAdapter) {
        static int counter = 0;
        std::vector<AdapterSpec> adapters;
        for (Part& part : binding->parts_) {
            std::string name = "Bind";
            for (char c : part.path) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
            name += "_" + std::to_string(++counter);
            AdapterSpec adapter;
            adapter.name = name;
            adapter.target = part.path;
            adapter.scale = effective.scale;
            adapter.bias = effective.bias;
            adapter.min = effective.min;
            adapter.max = effective.max;
            adapter.threshold = effective.threshold;
            adapter.trigger = effective.trigger.toStdString();
            adapters.push_back(adapter);
            part.adapter = name;
            part.target = "@" + name;
        }
        binding->adapterReady_ = false;
        // Commands are queued in order behind this task, so the adapters exist before them.
        worker.runTask(
            [adapters](Simulator& s) {
                for (const AdapterSpec& adapter : adapters) {
                    if (Result r = s.addAdapter(adapter); !r) return r;
                }
                return Result::success();
            },
            [self = QPointer<FieldBinding>(binding)](const Result& r) {
                if (!self) return;
                self->adapterReady_ = true;
                if (!r) Q_EMIT self->answered(false, QString::fromStdString(r.message));
            });
    } else if (model) {
        binding->trigger_ = effective.trigger.toStdString();
    }
    // The widget leaves with its binding and the binding with its widget.
    connect(widget, &QObject::destroyed, binding, &QObject::deleteLater);
    connect(&worker, &SimulationWorker::frameReady, binding, &FieldBinding::onFrame);
    binding->onFrame(worker.frame());
    return binding;
}

bool FieldBinding::wire(QWidget* widget, QString* reason) {
    auto refuse = [reason](const QString& why) {
        if (reason) *reason = why;
        return false;
    };
    const QMetaObject* meta = widget->metaObject();
    const QString type =
        QStringLiteral("%1 (%2)").arg(spec_.widgetType, QLatin1String(meta->className()));
    const QMetaProperty value = meta->userProperty();
    if (!value.isValid()) {
        return refuse(tr("the widget %1 cannot be bound: it declares no USER property (the "
                         "steering contract of widgets/steering_value.h)")
                          .arg(type));
    }
    if (value.metaType() != QMetaType::fromType<QList<double>>()) {
        return refuse(tr("the widget %1 cannot be bound: its USER property %2 is a %3, not a "
                         "QList<double>")
                          .arg(type, QLatin1String(value.name()), QLatin1String(value.typeName())));
    }
    if (!value.isReadable() || !value.isWritable() || !value.hasNotifySignal()) {
        return refuse(tr("the widget %1 cannot be bound: its USER property %2 needs READ, WRITE "
                         "and NOTIFY")
                          .arg(type, QLatin1String(value.name())));
    }
    const qsizetype size = value.read(widget).value<QList<double>>().size();
    if (size != static_cast<qsizetype>(elementCount_)) {
        return refuse(tr("the widget %1 steers %2 numbers, %3 has %4")
                          .arg(type)
                          .arg(size)
                          .arg(spec_.fieldPath)
                          .arg(elementCount_));
    }
    const int dragging = meta->indexOfProperty(widgets::steering::kDraggingProperty);
    if (dragging >= 0) {
        const QMetaProperty property = meta->property(dragging);
        if (property.metaType() != QMetaType::fromType<bool>() || !property.isReadable()) {
            return refuse(tr("the widget %1 cannot be bound: its dragging property is not a "
                             "readable bool")
                              .arg(type));
        }
        draggingProperty_ = property;
    }
    valueProperty_ = value;
    const QMetaObject& self = staticMetaObject;
    connect(widget, value.notifySignal(), this,
            self.method(self.indexOfSlot("onWidgetValueChanged()")));
    const int finished = meta->indexOfSignal(widgets::steering::kFinishedSignal);
    if (finished >= 0) {
        connect(widget, meta->method(finished), this,
                self.method(self.indexOfSlot("onWidgetEditingFinished()")));
    }
    return true;
}

void FieldBinding::configureWidget(const Field& field) {
    const FieldMeta& meta = field.meta();
    const QMetaObject* widgetMeta = widget_->metaObject();
    const int index = widgetMeta->indexOfProperty(widgets::steering::kFieldProperty);
    if (index >= 0) {
        const QMetaProperty property = widgetMeta->property(index);
        if (property.metaType() == QMetaType::fromType<widgets::SteeringField>() &&
            property.isWritable()) {
            widgets::SteeringField described;
            described.path = QString::fromStdString(field.path());
            described.unit = QString::fromStdString(meta.unit);
            described.minimum = meta.min;
            described.maximum = meta.max;
            if (auto v = fieldValue(worker_.frame()))
                described.value = QList<double>(v->begin(), v->end());
            described.description = QString::fromStdString(meta.description);
            property.write(widget_, QVariant::fromValue(described));
        }
    }
    widget_->setToolTip(QString::fromStdString(field.path() + " — " + meta.description));
}

Values FieldBinding::widgetValue() const {
    if (!widget_) return {};
    const QList<double> list = valueProperty_.read(widget_).value<QList<double>>();
    return Values(list.begin(), list.end());
}

void FieldBinding::showValue(const Values& value) {
    if (!widget_) return;
    valueProperty_.write(widget_, QVariant::fromValue(QList<double>(value.begin(), value.end())));
    // What the widget shows, as it fitted it (wrapped angles): the base a model binding's next
    // change is compared with.
    reference_ = widgetValue();
}

bool FieldBinding::isDragging() const {
    return widget_ && draggingProperty_.isValid() && draggingProperty_.read(widget_).toBool();
}

void FieldBinding::onWidgetValueChanged() {
    if (widget_) onUserValue(widgetValue());
}

void FieldBinding::onWidgetEditingFinished() {
    if (widget_) onUserFinished(widgetValue());
}

std::optional<Values> FieldBinding::fieldValue(const views::SimulationFrame& frame) const {
    const views::FrameLayout& layout = worker_.layout();
    if (!layout.holds(frame)) return std::nullopt;
    Values v;
    v.reserve(elementCount_);
    for (const Part& part : parts_) {
        if (part.index >= layout.fieldCount()) return std::nullopt;
        for (std::size_t i = 0; i < part.count; ++i) {
            v.push_back(layout.elementAsDouble(frame, part.index, i));
        }
    }
    if (spec_.useAdapter && spec_.scale != 0.0) {  // show the adapter's input, not its output
        for (double& x : v) x = (x - spec_.bias) / spec_.scale;
    }
    return v;
}

void FieldBinding::onUserValue(const Values& value) {
    if (isDragging()) {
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
    if (!widget_ || inFlight_ > 0 || isDragging()) return;
    if (auto v = fieldValue(frame)) showValue(*v);
}

void FieldBinding::sendValue(const Values& value) {
    const SteeringAction action = spec_.force ? SteeringAction::Force : SteeringAction::Set;
    std::vector<SteeringCommand> commands;
    // An adapter's previous input is the binding's own (the frames show only its output field).
    std::vector<std::optional<SteeringController::Previous>> previous;
    const bool known = reference_.size() == value.size();
    std::size_t offset = 0;
    for (const Part& part : parts_) {
        // A model binding sends only the fields that change (one gesture moves one element, so
        // its commands merge into one undo entry); a field binding always sends its value.
        bool changed = !model_ || !known;
        for (std::size_t i = 0; !changed && i < part.count && offset + i < value.size(); ++i) {
            changed = value[offset + i] != reference_[offset + i];
        }
        if (changed) {
            SteeringCommand command;
            command.action = action;
            command.target = part.target;
            auto text = [&part](double x) {
                if (part.kind == widgets::ValueKind::Bool) {
                    return std::string(x != 0.0 ? "true" : "false");
                }
                if (part.kind == widgets::ValueKind::Integer)
                    return std::to_string(std::llround(x));
                return formatDouble(x);
            };
            command.value.isList = part.count > 1;
            Literal before;
            before.isList = command.value.isList;
            for (std::size_t i = 0; i < part.count && offset + i < value.size(); ++i) {
                command.value.items.push_back(text(value[offset + i]));
                if (known) before.items.push_back(formatDouble(reference_[offset + i]));
            }
            previous.emplace_back();
            if (known && part.target.rfind('@', 0) == 0) {
                previous.back() = SteeringController::Previous{
                    QString::fromStdString(before.toText()), spec_.force && !firstSend_};
            }
            commands.push_back(std::move(command));
        }
        offset += part.count;
    }
    if (commands.empty()) return;  // a model binding's value that changes no field
    // Without adapters a model binding fires its trigger itself, after the elements.
    if (model_ && !trigger_.empty()) {
        commands.push_back({SteeringAction::Trigger, trigger_, {}});
        previous.emplace_back();
    }
    sentThisFrame_ = true;
    ++commandsSent_;
    sentAtSerials_.push_back(lastSerial_);
    if (sentAtSerials_.size() > kSerialsKept) sentAtSerials_.pop_front();
    lastSent_ = value;
    reference_ = value;
    // One gesture from the press to the release (onUserFinished): the drag is one undo entry;
    // so are the several commands of one change (an element and the trigger).
    if ((isDragging() || commands.size() > 1) && gesture_ == 0) {
        gesture_ = steering_.beginGesture();
    }
    for (std::size_t k = 0; k < commands.size(); ++k) sendCommand(commands[k], previous[k]);
    firstSend_ = false;
    if (!isDragging()) gesture_ = 0;
}

void FieldBinding::sendCommand(const SteeringCommand& command,
                               const std::optional<SteeringController::Previous>& previous) {
    ++inFlight_;
    Q_EMIT commandSent(command);
    auto answer = [self = QPointer<FieldBinding>(this)](const Result& r) {
        if (!self) return;
        --self->inFlight_;
        Q_EMIT self->answered(r.ok, QString::fromStdString(r.message));
    };
    if (previous) {
        steering_.send(command, gesture_, *previous, std::move(answer));
    } else {
        steering_.send(command, gesture_, std::move(answer));
    }
}

}  // namespace leme::gui::binding
