#pragma once
// Issue 7's binding (thesis 5.4.4): one steering widget from the WidgetFactory bound to one field.
// The user's edits become set or force commands, optionally through a steering adapter created
// in the kernel for the binding; while dragging at most one command goes out per frame (the
// latest value waits for the next frame) and the value on release is always sent. When the user
// is not dragging the widget follows the field's live value from the frames (setValue() never
// emits, so there is no feedback loop), so several widgets on one field stay coherent.

#include <QObject>
#include <QPointer>
#include <QString>
#include <QVariant>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "kernel/steering_adapter.h"
#include "kernel/steering_command.h"
#include "widgets/steering_value.h"

class QWidget;

namespace leme {
class Field;
}
namespace leme::widgets {
class WidgetFactory;
}
namespace leme::views {
struct SimulationFrame;
}

namespace leme::gui {
class SimulationWorker;
class SteeringController;

namespace binding {

// What the user chose in the linkage dialog; saved with the layout.
struct BindingSpec {
    QString fieldPath;   // "Sun.Sun_Y_Position_J"
    QString widgetType;  // a WidgetFactory type name
    bool force = false;  // force instead of set
    bool useAdapter = false;
    double scale = 1.0;
    double bias = 0.0;
    std::optional<double> min;
    std::optional<double> max;
    double threshold = 0.0;
    QString trigger;  // "Instance.EntryPoint", empty for none

    QVariantMap toVariant() const;
    static BindingSpec fromVariant(const QVariantMap& map);
};

// SI unit text ("m", "N m", "rad/s", "kg m^2") as base-dimension exponents ("L", "M L^2 T^-2");
// angles and empty units are "1". An unknown unit gives itself back, so it matches only itself.
QString unitDimension(const std::string& unit);
// The widgets' view of a field: kind, element count and dimension.
widgets::ValueDescription describeField(const Field& field);

class FieldBinding : public QObject {
    Q_OBJECT
  public:
    // Creates the widget (parent `parent`) and binds it; nullptr when the field is unknown, the
    // widget type does not fit it (*reason has the factory's why) or the scenario is not ready.
    // With an adapter, it is created in the kernel by a posted task before the first command.
    // Commands go through `steering` (the workbench's one steering path); a drag's commands are
    // one gesture there, so one undo entry.
    static FieldBinding* create(SimulationWorker& worker, SteeringController& steering,
                                const widgets::WidgetFactory& factory,
                                const BindingSpec& spec, QWidget* parent, QString* reason,
                                QObject* owner = nullptr);
    ~FieldBinding() override;

    const BindingSpec& spec() const { return spec_; }
    QWidget* widget() const { return widget_; }
    // "@Name" when an adapter is used, else the field path.
    QString target() const { return QString::fromStdString(target_); }
    QString adapterName() const { return QString::fromStdString(adapterName_); }

    // Statistics for the tests and the status line.
    std::uint64_t commandsSent() const { return commandsSent_; }
    // The frame serial seen when each command was sent (the coalescing guarantee: distinct while
    // dragging).
    const std::vector<std::uint64_t>& sentAtSerials() const { return sentAtSerials_; }
    const std::vector<double>& lastSentValue() const { return lastSent_; }
    bool hasPending() const { return pending_.has_value(); }

  Q_SIGNALS:
    void commandSent(const leme::SteeringCommand& command);
    void answered(bool ok, const QString& message);

  private:
    FieldBinding(SimulationWorker& worker, SteeringController& steering, BindingSpec spec,
                 QObject* owner);
    bool wire(QWidget* widget, QString* reason);
    void configureWidget(const Field& field);
    void onUserValue(const std::vector<double>& value);
    void onUserFinished(const std::vector<double>& value);
    void onFrame(const views::SimulationFrame& frame);
    void sendValue(const std::vector<double>& value);
    std::optional<std::vector<double>> fieldValue(const views::SimulationFrame& frame) const;

    SimulationWorker& worker_;
    SteeringController& steering_;
    int gesture_ = 0;  // the drag in progress, 0 between drags
    BindingSpec spec_;
    QPointer<QWidget> widget_;
    std::size_t fieldIndex_ = 0;
    std::size_t elementCount_ = 0;
    widgets::ValueKind kind_ = widgets::ValueKind::Double;
    std::string target_;
    std::string adapterName_;
    bool adapterReady_ = true;

    std::function<void(const std::vector<double>&)> show_;  // setValue, never emits
    std::function<bool()> dragging_;

    std::uint64_t lastSerial_ = 0;
    bool sentThisFrame_ = false;
    std::optional<std::vector<double>> pending_;
    int inFlight_ = 0;  // commands sent and not answered: the frames may still show the old value
    std::uint64_t commandsSent_ = 0;
    std::vector<std::uint64_t> sentAtSerials_;
    std::vector<double> lastSent_;
};

}  // namespace binding
}  // namespace leme::gui
