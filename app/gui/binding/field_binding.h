#pragma once
// Issue 7's binding (thesis 5.4.4): one steering widget from the WidgetFactory bound to one field,
// or (issue 14) to the fields of a model a widget steers as a whole (OrbitalElements: the six
// elements of SCDynamics, then its UpdateStateVector). The widget is bound through Qt's property
// system only (the contract is in widgets/steering_value.h): its USER property `steeringValue`
// with its NOTIFY signal, a `dragging` property, an `editingFinished()` signal and an optional
// `steeringField` property; no widget type is named here, so a new widget touches widgets/ only.
// The user's edits become set or force commands, optionally through steering adapters created
// in the kernel for the binding; while dragging at most one command goes out per frame (the
// latest value waits for the next frame) and the value on release is always sent. When the user
// is not dragging the widget follows the field's live value from the frames (the property's
// WRITE never emits, so there is no feedback loop), so several widgets on one field stay
// coherent.
#include <QMetaProperty>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QVariant>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "app/gui/steering/steering_controller.h"
#include "kernel/steering_adapter.h"
#include "kernel/steering_command.h"
#include "widgets/steering_value.h"

class QWidget;

namespace leme {
class Field;
class Model;
class Simulator;
}  // namespace leme
namespace leme::widgets {
class WidgetFactory;
struct WidgetType;
}  // namespace leme::widgets
namespace leme::views {
struct SimulationFrame;
}

namespace leme::gui {
class SimulationWorker;

namespace binding {

// What the user chose in the linkage dialog; saved with the layout (INI keys field, widget,
// force, adapter, scale, bias, min, max, threshold, trigger).
struct BindingSpec {
    // A field, "Sun.Sun_Y_Position_J"; or, for a widget type with a model signature
    // (widgets::ModelSignature), a model, "SCDynamics": its element fields are found by name.
    QString fieldPath;
    QString widgetType;  // a WidgetFactory type name
    bool force = false;  // force instead of set
    // Through steering adapters (one per field) that apply scale, bias, limits and threshold
    // and fire `trigger`. A model binding takes no scale, bias, limits or threshold.
    bool useAdapter = false;
    double scale = 1.0;
    double bias = 0.0;
    std::optional<double> min;
    std::optional<double> max;
    double threshold = 0.0;
    // "Instance.EntryPoint", empty for none. A field binding fires it through its adapter only;
    // a model binding after every change: through its adapters with useAdapter, else as a
    // trigger command after the element commands. Empty for a model binding: the model's entry
    // point the widget names (OrbitalElements: UpdateStateVector), if it has it.
    QString trigger;

    QVariantMap toVariant() const;
    static BindingSpec fromVariant(const QVariantMap& map);
};

// SI unit text ("m", "N m", "rad/s", "kg m^2") as base-dimension exponents ("L", "M L^2 T^-2");
// angles and empty units are "1". An unknown unit gives itself back, so it matches only itself.
QString unitDimension(const std::string& unit);
// The widgets' view of a field: kind, element count and dimension.
widgets::ValueDescription describeField(const Field& field);

// The fields of `model` a widget type with a model signature steers, one per element in the
// signature's order (a field whose name is an element's name or ends with "_" and it; the first
// name that matches exactly one of the model's own fields). False with *reason when an element
// has no field, or an ambiguous one, or one of the wrong kind.
bool resolveElements(const Model& model, const widgets::WidgetType& type,
                     std::vector<const Field*>* fields, QString* reason = nullptr);
// The factory's types that can steer `model` as a whole.
QStringList typesForModel(const widgets::WidgetFactory& factory, const Model& model);
// The entry point a model binding of `type` fires on `model` when the spec names none
// ("SCDynamics.UpdateStateVector"); empty when the model has none of the type's.
QString defaultTrigger(const Model& model, const widgets::WidgetType& type);

class FieldBinding : public QObject {
    Q_OBJECT
  public:
    // Creates the widget (parent `parent`) and binds it; nullptr when the field (or model) is
    // unknown, the widget type does not fit it (*reason has the factory's why), the widget does
    // not declare the steering contract or the scenario is not ready.
    // With an adapter, it is created in the kernel by a posted task before the first command.
    // Commands go through `steering` (the workbench's one steering path); a drag's commands are
    // one gesture there, so one undo entry.
    static FieldBinding* create(SimulationWorker& worker, SteeringController& steering,
                                const widgets::WidgetFactory& factory, const BindingSpec& spec,
                                QWidget* parent, QString* reason, QObject* owner = nullptr);
    // Binds `widget`, made by create() for `spec` and whose binding is gone, to the scenario
    // open now: the same scenario opened again keeps its widgets where the user put them.
    // nullptr (the widget left as it is) for whatever create() refuses.
    static FieldBinding* rebind(SimulationWorker& worker, SteeringController& steering,
                                const widgets::WidgetFactory& factory, const BindingSpec& spec,
                                QWidget* widget, QString* reason, QObject* owner = nullptr);
    ~FieldBinding() override;

    const BindingSpec& spec() const { return spec_; }
    QWidget* widget() const { return widget_; }
    // "@Name" when an adapter is used, else the field path; a model binding's model path.
    QString target() const;
    // Each field's command target ("@Name" or the field path), in the widget's element order.
    QStringList targets() const;
    // The fields steered, in order: one, or a model binding's element fields.
    QStringList fieldPaths() const;
    bool isModelBinding() const { return model_; }
    // The first adapter's name (empty without adapters); all of them.
    QString adapterName() const;
    QStringList adapterNames() const;

    // Statistics for the tests and the status line. A "sent value" is one step of the user's
    // edit: one command for a field binding; a model binding's commands for the fields that
    // changed, and its trigger.
    std::uint64_t commandsSent() const { return commandsSent_; }
    // The frame serial seen when each of the last kSerialsKept commands was sent, oldest first
    // (the coalescing guarantee: distinct while dragging). Bounded: a binding lives all session.
    static constexpr std::size_t kSerialsKept = 1000;
    const std::deque<std::uint64_t>& sentAtSerials() const { return sentAtSerials_; }
    const std::vector<double>& lastSentValue() const { return lastSent_; }
    bool hasPending() const { return pending_.has_value(); }

  Q_SIGNALS:
    void commandSent(const leme::SteeringCommand& command);
    void answered(bool ok, const QString& message);

  private Q_SLOTS:
    // Connected by meta-method to the widget's NOTIFY and editingFinished() signals.
    void onWidgetValueChanged();
    void onWidgetEditingFinished();

  private:
    // One field the binding steers: its place in the frames and its command target.
    struct Part {
        std::size_t index = 0;  // in the frame layout
        std::size_t count = 0;  // elements
        widgets::ValueKind kind = widgets::ValueKind::Double;
        std::string path;    // the field
        std::string target;  // the field, or "@Adapter"
        std::string adapter;
    };

    FieldBinding(SimulationWorker& worker, SteeringController& steering, BindingSpec spec,
                 QObject* owner);
    // create() when `existing` is null (the widget made with `parent`), else rebind().
    static FieldBinding* make(SimulationWorker& worker, SteeringController& steering,
                              const widgets::WidgetFactory& factory, const BindingSpec& spec,
                              QWidget* existing, QWidget* parent, QString* reason, QObject* owner);
    bool wire(QWidget* widget, QString* reason);
    void configureWidget(const Field& field);
    std::vector<double> widgetValue() const;
    void showValue(const std::vector<double>& value);  // the property's WRITE, never emits
    bool isDragging() const;
    void onUserValue(const std::vector<double>& value);
    void onUserFinished(const std::vector<double>& value);
    void onFrame(const views::SimulationFrame& frame);
    void sendValue(const std::vector<double>& value);
    void sendCommand(const SteeringCommand& command,
                     const std::optional<SteeringController::Previous>& previous);
    std::optional<std::vector<double>> fieldValue(const views::SimulationFrame& frame) const;

    SimulationWorker& worker_;
    SteeringController& steering_;
    int gesture_ = 0;  // the drag in progress, 0 between drags
    BindingSpec spec_;
    QPointer<QWidget> widget_;
    std::vector<Part> parts_;
    bool model_ = false;   // a model binding: only the changed fields are sent, then the trigger
    std::string trigger_;  // a model binding's trigger command, without adapters
    std::size_t elementCount_ = 0;
    bool adapterReady_ = true;

    QMetaProperty valueProperty_;     // the USER property, QList<double>
    QMetaProperty draggingProperty_;  // invalid: never dragging
    std::vector<double> reference_;   // what the kernel has, as far as the binding knows
    bool firstSend_ = true;           // a forced binding's first command is what forces it

    std::uint64_t lastSerial_ = 0;
    bool sentThisFrame_ = false;
    std::optional<std::vector<double>> pending_;
    int inFlight_ = 0;  // commands sent and not answered: the frames may still show the old value
    std::uint64_t commandsSent_ = 0;
    std::deque<std::uint64_t> sentAtSerials_;
    std::vector<double> lastSent_;
};

}  // namespace binding
}  // namespace leme::gui
