// Issue 7's binding on the baseline scenario: a widget type that cannot steer a field is refused
// with the factory's reason; a Vector3D widget forcing the Sun position moves the Sun in the
// kernel; a knob forcing the BAPTA commanded angle turns the solar array; dragging sends at most
// one command per frame and always the value on release; bindings come back with the scenario,
// and the same scenario opened again (a branch) keeps the bound widget, rebound, in its dock.
// Issue 14: every widget type the factory offers binds, by its properties alone, to a field of
// the baseline (OrbitalElements to the six elements of SCDynamics, firing UpdateStateVector) and
// a user change on it reaches the kernel; a widget without the steering contract is refused.

#include <QCheckBox>
#include <QComboBox>
#include <QDateTimeEdit>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QListWidget>
#include <QMouseEvent>
#include <QPointer>
#include <QScreen>
#include <QStringList>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "app/gui/binding/binding_manager.h"
#include "app/gui/binding/field_binding.h"
#include "app/gui/binding/linkage_dialog.h"
#include "app/gui/steering/steering_controller.h"
#include "app/gui/user_layouts.h"
#include "gui_test_support.h"
#include "widgets/knob_widget.h"
#include "widgets/orbital_elements_widget.h"
#include "widgets/torque_pad_widget.h"
#include "widgets/vector3d_widget.h"

using namespace leme;
using namespace leme::gui;
using leme::gui::testing::mouse;
using namespace leme::gui::binding;

namespace {

std::vector<double> numbers(const QString& text) {
    QString t = text;
    t.remove(QLatin1Char('[')).remove(QLatin1Char(']'));
    std::vector<double> out;
    for (const QString& item : t.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        out.push_back(item.trimmed().toDouble());
    }
    return out;
}

// Turns the knob by `degrees` of its dial in `moves` steps, waiting `waitMs` between moves.
void turnKnob(widgets::KnobWidget* knob, double degrees, int moves, int waitMs) {
    double angle = 45.0;
    mouse(knob, QEvent::MouseButtonPress, knob->pointAt(angle), Qt::LeftButton);
    for (int i = 0; i < moves; ++i) {
        angle += degrees / moves;
        mouse(knob, QEvent::MouseMove, knob->pointAt(angle), Qt::LeftButton);
        if (waitMs > 0) QTest::qWait(waitMs);
    }
    mouse(knob, QEvent::MouseButtonRelease, knob->pointAt(angle), Qt::NoButton);
}

// The kernel's value of a field as numbers (a bool is 0 or 1).
std::vector<double> kernelNumbers(SimulationWorker& worker, const QString& path) {
    const QString text = testing::kernelValue(worker, path.toStdString());
    if (text == QLatin1String("true")) return {1.0};
    if (text == QLatin1String("false")) return {0.0};
    return numbers(text);
}

// The kernel's values of the binding's fields, one after the other.
std::vector<double> kernelNumbers(SimulationWorker& worker, const FieldBinding& binding) {
    std::vector<double> out;
    for (const QString& path : binding.fieldPaths()) {
        const std::vector<double> v = kernelNumbers(worker, path);
        out.insert(out.end(), v.begin(), v.end());
    }
    return out;
}

bool near(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::abs(a[i] - b[i]) > 1e-9 * std::max(1.0, std::abs(b[i]))) return false;
    }
    return true;
}

QString text(const std::vector<double>& v) {
    QStringList items;
    for (double x : v) items << QString::number(x, 'g', 17);
    return items.join(QStringLiteral(", "));
}

template <typename Field = QDoubleSpinBox>
Field* field(QWidget* w, const char* name) {
    auto* f = w->findChild<Field*>(QLatin1String(name));
    if (!f) qWarning("no field %s in %s", name, w->metaObject()->className());
    return f;
}

void key(QWidget* w, Qt::Key k) { QTest::keyClick(w, k); }

// The first screen's knob: the solar arrays' commanded angle, forced.
BindingSpec forcedCommandKnob() {
    BindingSpec spec;
    spec.fieldPath = QStringLiteral("BaptaController.Bapta_Y_CommandedAngle");
    spec.widgetType = QStringLiteral("Knob");
    spec.force = true;
    return spec;
}

bool allDistinct(const std::vector<std::uint64_t>& serials, std::size_t count) {
    for (std::size_t i = 1; i < count && i < serials.size(); ++i) {
        if (serials[i] == serials[i - 1]) return false;
    }
    return true;
}

}  // namespace

class BindingTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // Mesa, if GL is found (gui_test_support.h)
    }

    void init() {
        gui::UserLayouts::instance().remove(
            QStringLiteral("layouts"));  // each test starts with no bindings saved
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline")));
        // The baseline's first screen binds three widgets (its workbench.ini); closing their
        // docks unbinds them, as a user would, so each test counts only its own.
        for (FieldBinding* binding : std::vector(window_->bindings()->bindings())) {
            window_->bindings()->dockOf(binding)->close();
        }
        QTRY_VERIFY(window_->bindings()->bindings().empty());
    }

    void cleanup() { window_.reset(); }

    void describesFields() {
        QCOMPARE(unitDimension("N m"), QStringLiteral("M L^2 T^-2"));
        QCOMPARE(unitDimension("m"), QStringLiteral("L"));
        QCOMPARE(unitDimension("rad"), QStringLiteral("1"));
        QCOMPARE(unitDimension(""), QStringLiteral("1"));
        QCOMPARE(unitDimension("rad/s"), QStringLiteral("T^-1"));
        const Field* sun = window_->worker()->simulator()->findField("Sun.Sun_Y_Position_J");
        QVERIFY(sun);
        const widgets::ValueDescription d = describeField(*sun);
        QVERIFY(d.kind == widgets::ValueKind::Vector3);
        QCOMPARE(d.size, 3);
        QCOMPARE(d.unitDimension, QStringLiteral("L"));
        // The dialog lists only the compatible widgets.
        LinkageDialog dialog(*window_->worker()->simulator(), window_->bindings()->factory());
        dialog.setFilter(QStringLiteral("sun_y_position"));
        dialog.selectField(QStringLiteral("Sun.Sun_Y_Position_J"));
        QStringList types;
        for (int i = 0; i < dialog.widgetTypes()->count(); ++i) {
            types << dialog.widgetTypes()->itemData(i).toString();
        }
        QVERIFY2(types.contains(QStringLiteral("Vector3D")), qPrintable(types.join(',')));
        QVERIFY(!types.contains(QStringLiteral("Knob")));
        QCOMPARE(dialog.spec().fieldPath, QStringLiteral("Sun.Sun_Y_Position_J"));

        // The other way: a widget first, then only the fields it can steer. A Quaternion takes
        // four-element attitudes, so the spacecraft attitude is listed and the Sun vector not.
        dialog.setFilter(QString());
        dialog.setWidgetFilter(QStringLiteral("Quaternion"));
        QStringList listed;
        for (int i = 0; i < dialog.fieldList()->count(); ++i) {
            listed << dialog.fieldList()->item(i)->text();
        }
        QVERIFY(listed.contains(QStringLiteral("SCDynamics.SCDyn_Y_Attitude_J")));
        QVERIFY(!listed.contains(QStringLiteral("Sun.Sun_Y_Position_J")));
        QVERIFY(listed.size() < int(window_->worker()->simulator()->fields().size()));
        dialog.selectField(QStringLiteral("SCDynamics.SCDyn_Y_Attitude_J"));
        QCOMPARE(dialog.spec().widgetType, QStringLiteral("Quaternion"));
    }

    void refusesIncompatibleField() {
        BindingManager* bindings = window_->bindings();
        QString reason;
        BindingSpec spec;
        spec.fieldPath = QStringLiteral("Sun.Sun_Y_Position_J");
        spec.widgetType = QStringLiteral("Knob");
        QVERIFY(!bindings->bind(spec, &reason));
        QVERIFY2(reason.contains(QStringLiteral("Knob")), qPrintable(reason));
        QVERIFY(bindings->bindings().empty());
        spec.fieldPath = QStringLiteral("No.Such_Field");
        QVERIFY(!bindings->bind(spec, &reason));
        QVERIFY(reason.contains(QStringLiteral("No.Such_Field")));
    }

    void vectorForcesTheSun() {
        SimulationWorker* worker = window_->worker();
        const std::vector<double> before =
            numbers(testing::kernelValue(*worker, "Sun.Sun_Y_Position_J"));
        QCOMPARE(before.size(), std::size_t{3});
        BindingSpec spec;
        spec.fieldPath = QStringLiteral("Sun.Sun_Y_Position_J");
        spec.widgetType = QStringLiteral("Vector3D");
        spec.force = true;
        QString reason;
        FieldBinding* binding = window_->bindings()->bind(spec, &reason);
        QVERIFY2(binding, qPrintable(reason));
        auto* vector = qobject_cast<widgets::Vector3DWidget*>(binding->widget());
        QVERIFY(vector);
        QVERIFY(window_->bindings()->dockOf(binding));
        QTRY_VERIFY(vector->isVisible() && vector->width() > 60 && vector->height() > 60);
        // The widget follows the kernel: a magnitude of 1 is the Sun's present distance.
        QTRY_VERIFY(std::abs(vector->value()[0] - before[0]) < 1e-3 * std::abs(before[0]) + 1.0);

        const QPointF tip = vector->tipPosition();
        const QPointF centre = vector->sphereArea().center();
        mouse(vector, QEvent::MouseButtonPress, tip, Qt::LeftButton);
        QVERIFY(vector->isDragging());
        for (int i = 1; i <= 10; ++i) {
            const QPointF at = tip + (centre - tip) * (0.08 * i) + QPointF(0, -3.0 * i);
            mouse(vector, QEvent::MouseMove, at, Qt::LeftButton);
        }
        mouse(vector, QEvent::MouseButtonRelease, tip + (centre - tip) * 0.8 + QPointF(0, -30),
              Qt::NoButton);
        QVERIFY(!vector->isDragging());
        const widgets::Vec3 chosen = vector->value();
        QTRY_VERIFY(binding->commandsSent() >= 1);
        QCOMPARE(binding->lastSentValue(), std::vector<double>(chosen.begin(), chosen.end()));

        bool forced = false;
        QTRY_VERIFY_WITH_TIMEOUT(
            numbers(testing::kernelValue(*worker, "Sun.Sun_Y_Position_J", &forced)) ==
                std::vector<double>(chosen.begin(), chosen.end()),
            5000);
        QVERIFY(forced);
        const double moved =
            std::hypot(chosen[0] - before[0], chosen[1] - before[1], chosen[2] - before[2]);
        QVERIFY2(moved > 1e9, qPrintable(QString::number(moved)));
        // Running does not move it back: it is forced, and the widget shows the forced value.
        worker->runUntil(worker->frame().simulationTime + secondsToNanoseconds(2.0));
        QTRY_COMPARE_WITH_TIMEOUT(worker->state(), SimulatorState::Standby, 20000);
        QCOMPARE(numbers(testing::kernelValue(*worker, "Sun.Sun_Y_Position_J")),
                 std::vector<double>(chosen.begin(), chosen.end()));
        QCOMPARE(vector->value()[1], chosen[1]);

        window_->grab().save(QStringLiteral("/tmp/leme-bound-test.png"));
    }

    void knobTurnsTheSolarArray() {
        SimulationWorker* worker = window_->worker();
        const double sag0 = testing::kernelValue(*worker, "SAG1.SAG_Y_Angle").toDouble();
        BindingSpec spec = forcedCommandKnob();
        QString reason;
        FieldBinding* binding = window_->bindings()->bind(spec, &reason);
        QVERIFY2(binding, qPrintable(reason));
        auto* knob = qobject_cast<widgets::KnobWidget*>(binding->widget());
        QVERIFY(knob);
        QTRY_VERIFY(knob->isVisible() && knob->width() > 60 && knob->height() > 60);
        // The knob shows the kernel's commanded angle; a quarter turn of the dial is pi/2.
        turnKnob(knob, 90.0, 9, 0);
        const double commanded = knob->value();
        QTRY_VERIFY(
            std::abs(
                testing::kernelValue(*worker, "BaptaController.Bapta_Y_CommandedAngle").toDouble() -
                commanded) < 1e-12);
        bool forced = false;
        testing::kernelValue(*worker, "BaptaController.Bapta_Y_CommandedAngle", &forced);
        QVERIFY(forced);
        auto distance = [](double a, double b) {
            return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
        };
        const double gap0 = distance(sag0, commanded);
        const Nanoseconds target = worker->frame().simulationTime + secondsToNanoseconds(5.0);
        worker->runUntil(target);
        // Wait for the run itself, not just for a Standby the worker may still be in.
        QTRY_VERIFY_WITH_TIMEOUT(worker->frame().simulationTime >= target, 30000);
        QTRY_COMPARE_WITH_TIMEOUT(worker->state(), SimulatorState::Standby, 30000);
        const double sag1 = testing::kernelValue(*worker, "SAG1.SAG_Y_Angle").toDouble();
        const double gap1 = distance(sag1, commanded);
        QVERIFY2(
            gap1 < gap0 - 1e-3,
            qPrintable(
                QStringLiteral("SAG %1 -> %2, commanded %3").arg(sag0).arg(sag1).arg(commanded)));
        // The knob still shows the forced command, not the controller's own.
        QCOMPARE(knob->value(), commanded);
    }

    void dragIsCoalesced() {
        SimulationWorker* worker = window_->worker();
        BindingSpec spec = forcedCommandKnob();
        FieldBinding* binding = window_->bindings()->bind(spec);
        QVERIFY(binding);
        auto* knob = qobject_cast<widgets::KnobWidget*>(binding->widget());
        QTRY_VERIFY(knob->isVisible() && knob->width() > 60 && knob->height() > 60);

        // Held, with no event processed during the drag: no frame comes between the moves, so
        // the first move goes out and the rest waits; the release sends the last value.
        turnKnob(knob, 60.0, 30, 0);
        QCOMPARE(binding->commandsSent(), std::uint64_t{2});
        QCOMPARE(binding->lastSentValue(), std::vector<double>{knob->value()});
        QVERIFY(!binding->hasPending());
        QTRY_VERIFY(
            std::abs(
                testing::kernelValue(*worker, "BaptaController.Bapta_Y_CommandedAngle").toDouble() -
                knob->value()) < 1e-12);

        // Running as fast as possible, frames come at up to 60 Hz: at most one command each.
        window_->runHoldAction()->trigger();
        QTRY_COMPARE(worker->state(), SimulatorState::Executing);
        const std::uint64_t sentBefore = binding->commandsSent();
        const int moves = 40;
        turnKnob(knob, 120.0, moves, 4);
        const std::uint64_t sent = binding->commandsSent() - sentBefore;
        // An AFAP run can deliver a frame between any two moves, so this bound is "at most one
        // per move and frame"; the held case above shows the coalescing itself.
        QVERIFY2(sent >= 2 && sent <= static_cast<std::uint64_t>(moves) + 1,
                 qPrintable(QString::number(sent)));
        // Every command of the drag (all but the release's) went out on a different frame.
        std::vector<std::uint64_t> serials(
            binding->sentAtSerials().end() - static_cast<std::ptrdiff_t>(sent),
            binding->sentAtSerials().end());
        QVERIFY(allDistinct(serials, serials.size() - 1));
        QCOMPARE(binding->lastSentValue(), std::vector<double>{knob->value()});
        const double last = knob->value();
        window_->runHoldAction()->trigger();
        QTRY_COMPARE(worker->state(), SimulatorState::Standby);
        QTRY_VERIFY(
            std::abs(
                testing::kernelValue(*worker, "BaptaController.Bapta_Y_CommandedAngle").toDouble() -
                last) < 1e-12);
    }

    // A long session of single edits (issue 21's soak): the undo stack keeps its newest entries
    // up to its limit, and the binding the serials of its newest commands.
    void aLongSessionKeepsTheNewestUndoEntries() {
        SimulationWorker* worker = window_->worker();
        QUndoStack* undo = window_->undoStack();
        QVERIFY(undo->undoLimit() > 0);
        BindingSpec spec = forcedCommandKnob();
        FieldBinding* binding = window_->bindings()->bind(spec);
        QVERIFY(binding);
        auto* knob = qobject_cast<widgets::KnobWidget*>(binding->widget());
        QTRY_VERIFY(knob->isVisible());
        const int edits = std::max(undo->undoLimit(), int(FieldBinding::kSerialsKept)) + 100;
        for (int i = 0; i < edits; ++i) key(knob, Qt::Key_Up);  // each its own undo entry
        QCOMPARE(binding->commandsSent(), std::uint64_t(edits));
        QCOMPARE(binding->sentAtSerials().size(), FieldBinding::kSerialsKept);
        // Read after every command's answer (one queue): the stack holds its last entries.
        const QString last =
            testing::kernelValue(*worker, "BaptaController.Bapta_Y_CommandedAngle");
        QTRY_COMPARE(undo->count(), undo->undoLimit());
        QVERIFY2(undo->text(undo->count() - 1).endsWith(QLatin1Char(' ') + last),
                 qPrintable(undo->text(undo->count() - 1) + QStringLiteral(" / ") + last));
        undo->undo();  // the newest entry, undone: the value before the last edit
        QTRY_VERIFY(testing::kernelValue(*worker, "BaptaController.Bapta_Y_CommandedAngle") !=
                    last);
        QVERIFY(undo->text(undo->index() - 1) != undo->text(undo->index()));
    }

    void bindingsComeBackWithTheScenario() {
        BindingSpec spec = forcedCommandKnob();
        spec.useAdapter = true;
        spec.scale = 1.0;
        spec.max = 3.0;
        FieldBinding* binding = window_->bindings()->bind(spec);
        QVERIFY(binding);
        QVERIFY(binding->target().startsWith(QLatin1Char('@')));
        window_->close();
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline")));
        QCOMPARE(window_->bindings()->bindings().size(), std::size_t{1});
        FieldBinding* restored = window_->bindings()->bindings().front();
        QCOMPARE(restored->spec().fieldPath, spec.fieldPath);
        QVERIFY(restored->spec().useAdapter);
        QCOMPARE(restored->spec().max, std::optional<double>(3.0));
        // Through the adapter: the kernel clamps to its maximum.
        auto* knob = qobject_cast<widgets::KnobWidget*>(restored->widget());
        QDockWidget* restoredDock = window_->bindings()->dockOf(restored);
        QVERIFY(restoredDock);
        QTRY_VERIFY(knob->isVisible() && knob->width() > 60 && knob->height() > 60);
        knob->setValue(2.5);
        turnKnob(knob, 90.0, 3, 0);  // 2.5 + pi/2 > 3
        QTRY_VERIFY(std::abs(testing::kernelValue(*window_->worker(),
                                                  "BaptaController.Bapta_Y_CommandedAngle")
                                 .toDouble() -
                             3.0) < 1e-12);
        // Closing the dock removes the binding, and it is not restored again.
        window_->bindings()->dockOf(restored)->close();
        QTRY_VERIFY(window_->bindings()->bindings().empty());
        window_->close();
        window_ = std::make_unique<MainWindow>();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline")));
        QVERIFY(window_->bindings()->bindings().empty());
    }

    void aReopenKeepsTheBoundWidgetInItsDockAndBindsItToTheNewRun() {
        // A branch opens the open scenario again (SessionController::branchHere). Its rows the
        // same, the window is neither laid out again nor held from painting: the bound widget
        // is the same widget, in the same dock and place, bound to the new run. The new run's
        // kernel has the binding's adapter again, or the knob's command would not be clamped.
        BindingSpec spec = forcedCommandKnob();
        spec.useAdapter = true;
        spec.max = 3.0;
        FieldBinding* binding = window_->bindings()->bind(spec);
        QVERIFY(binding);
        const QPointer<QWidget> widget = binding->widget();
        const QPointer<QDockWidget> dock = window_->bindings()->dockOf(binding);
        QTRY_VERIFY(dock->isVisible() && widget->width() > 60);
        const QRect placed = dock->geometry();
        const QString oldAdapter = binding->adapterName();

        int heldTurns = 0;
        QVERIFY(testing::openCountingHeldTurns(*window_, testing::scenarioPath("baseline"),
                                               &heldTurns));
        QCOMPARE(heldTurns, 0);

        QCOMPARE(window_->bindings()->bindings().size(), std::size_t{1});
        FieldBinding* again = window_->bindings()->bindings().front();
        QCOMPARE(again->widget(), widget.data());
        QCOMPARE(window_->bindings()->dockOf(again), dock.data());
        QVERIFY(dock->isVisible());
        QCOMPARE(dock->geometry(), placed);
        QVERIFY(again->adapterName() != oldAdapter);
        auto* knob = qobject_cast<widgets::KnobWidget*>(again->widget());
        QVERIFY(knob);
        knob->setValue(2.5);
        turnKnob(knob, 90.0, 3, 0);  // 2.5 + pi/2 > 3: the adapter's maximum
        QTRY_VERIFY(std::abs(testing::kernelValue(*window_->worker(),
                                                  "BaptaController.Bapta_Y_CommandedAngle")
                                 .toDouble() -
                             3.0) < 1e-12);
        // Closing the kept dock unbinds it, as any binding's.
        dock->close();
        QTRY_VERIFY(window_->bindings()->bindings().empty());
    }

    void everyDockOpenKeepsTheWindowOnTheScreen() {
        // A dock's contents scroll when it is smaller than they are (scrolling_dock_content.h):
        // with every dock open and five widgets bound, eleven docks in the right-hand column,
        // the window's minimum still fits the screen, so the window does not grow past it.
        const std::vector<std::pair<const char*, const char*>> widgets = {
            {"Vector3D", "Sun.Sun_Y_Position_J"},
            {"Quaternion", "SCDynamics.SCDyn_Y_Attitude_J"},
            {"OrbitalElements", "SCDynamics"},
            {"Knob", "BaptaController.Bapta_Y_CommandedAngle"},
            {"TorquePad", "SCDynamics.SCDyn_U_PerturbationTorque_B"},
        };
        for (const auto& [type, path] : widgets) {
            BindingSpec spec;
            spec.widgetType = QLatin1String(type);
            spec.fieldPath = QLatin1String(path);
            QString reason;
            QVERIFY2(window_->bindings()->bind(spec, &reason), qPrintable(reason));
        }
        for (QDockWidget* dock : window_->findChildren<QDockWidget*>()) dock->show();
        const int screen = window_->screen()->availableGeometry().height();
        QTest::qWait(200);  // the layout requests are handled
        QVERIFY2(window_->minimumSizeHint().height() <= screen,
                 qPrintable(QStringLiteral("the window needs %1 px of %2")
                                .arg(window_->minimumSizeHint().height())
                                .arg(screen)));
        QVERIFY2(window_->height() <= screen, qPrintable(QString::number(window_->height())));
    }

    // Issue 14: one row per factory type, a compatible field of the baseline and a user change.
    void everyFactoryWidgetBindsAndSteers() {
        SimulationWorker* worker = window_->worker();
        struct Row {
            const char* type;
            const char* target;
            bool force;
            bool adapter;
            std::function<void(QWidget*)> change;
        };
        const std::vector<Row> rows = {
            {"Vector3D", "Sun.Sun_Y_Position_J", true, false,
             [](QWidget* w) { field(w, "azimuth")->stepBy(20); }},
            {"Quaternion", "SCDynamics.SCDyn_Y_Attitude_J", false, false,
             [](QWidget* w) { field(w, "yaw")->stepBy(15); }},
            // Through adapters that fire UpdateStateVector, as the linkage dialog proposes.
            {"OrbitalElements", "SCDynamics", false, true,
             [](QWidget* w) { field(w, "raan")->stepBy(10); }},
            {"Analemma", "Sun.Sun_Y_Position_J", true, false,
             [](QWidget* w) {
                 auto* date = w->findChild<QDateTimeEdit*>();
                 date->setDateTime(date->dateTime().addDays(40));
             }},
            {"Irradiance", "Sun.Sun_Y_Distance", true, false,
             [](QWidget* w) { field(w, "level")->stepBy(5); }},
            {"Knob", "BaptaController.Bapta_Y_CommandedAngle", true, false,
             [](QWidget* w) {
                 for (int i = 0; i < 5; ++i) key(w, Qt::Key_Up);
             }},
            {"Slider", "SunIrradiance.SunIrr_P_SolarConstant", false, false,
             [](QWidget* w) { field(w, "field")->stepBy(3); }},
            {"Toggle", "CSSAsbShadow.CSS_P_PanelShadows", false, false,
             [](QWidget* w) {
                 mouse(w, QEvent::MouseButtonPress, w->rect().center(), Qt::LeftButton);
                 mouse(w, QEvent::MouseButtonRelease, w->rect().center(), Qt::NoButton);
             }},
            {"TorquePad", "SCDynamics.SCDyn_U_PerturbationTorque_B", true, false,
             [](QWidget* w) {
                 auto* pad = qobject_cast<widgets::TorquePadWidget*>(w);
                 pad->setLatched(true);  // the torque stays after the release
                 const QPointF centre = pad->padArea().center();
                 const double r = 0.5 * pad->padArea().width();
                 mouse(pad, QEvent::MouseButtonPress, centre + QPointF(0.2 * r, 0), Qt::LeftButton);
                 mouse(pad, QEvent::MouseMove, centre + QPointF(0.5 * r, -0.3 * r), Qt::LeftButton);
                 mouse(pad, QEvent::MouseButtonRelease, centre + QPointF(0.5 * r, -0.3 * r),
                       Qt::NoButton);
             }},
        };
        // Every type the factory offers has its row: a new widget type fails here until it does.
        QStringList covered;
        for (const Row& row : rows) covered << QLatin1String(row.type);
        QStringList offered = window_->bindings()->factory().typeNames();
        offered.sort();
        covered.sort();
        QCOMPARE(covered, offered);

        const std::vector<double> position0 =
            kernelNumbers(*worker, QStringLiteral("SCDynamics.SCDyn_Y_Position_J"));
        for (const Row& row : rows) {
            const QString type = QLatin1String(row.type);
            BindingSpec spec;
            spec.fieldPath = QLatin1String(row.target);
            spec.widgetType = type;
            spec.force = row.force;
            spec.useAdapter = row.adapter;
            QString reason;
            FieldBinding* binding = window_->bindings()->bind(spec, &reason);
            QVERIFY2(binding, qPrintable(type + QStringLiteral(": ") + reason));
            QWidget* widget = binding->widget();
            QTRY_VERIFY2(widget->isVisible() && widget->width() > 20 && widget->height() > 10,
                         qPrintable(type));
            // Bound by its properties: the USER property is the value, as numbers.
            const QMetaProperty user = widget->metaObject()->userProperty();
            QVERIFY2(user.isValid(), qPrintable(type));
            // The widget shows the kernel's value before the user touches it (the analemma the
            // day whose Sun direction is nearest).
            QTRY_VERIFY2(type == QLatin1String("Analemma") ||
                             near(kernelNumbers(*worker, *binding),
                                  [&] {
                                      const auto l = user.read(widget).value<QList<double>>();
                                      return std::vector<double>(l.begin(), l.end());
                                  }()),
                         qPrintable(type));
            const std::uint64_t sent = binding->commandsSent();
            row.change(widget);
            QTRY_VERIFY2(binding->commandsSent() > sent, qPrintable(type));
            const QList<double> shown = user.read(widget).value<QList<double>>();
            QCOMPARE(binding->lastSentValue(), std::vector<double>(shown.begin(), shown.end()));
            // The change reached the kernel.
            QTRY_VERIFY2_WITH_TIMEOUT(
                near(kernelNumbers(*worker, *binding), binding->lastSentValue()),
                qPrintable(type + QStringLiteral(": kernel ") +
                           text(kernelNumbers(*worker, *binding)) + QStringLiteral(", sent ") +
                           text(binding->lastSentValue())),
                5000);
            // Closing the dock removes the binding, so the next widget has the room.
            window_->bindings()->dockOf(binding)->close();
            QTRY_VERIFY(window_->bindings()->bindings().empty());
        }
        // The RAAN change went through the adapters and their trigger: the orbit moved.
        const std::vector<double> position1 =
            kernelNumbers(*worker, QStringLiteral("SCDynamics.SCDyn_Y_Position_J"));
        QCOMPARE(position1.size(), std::size_t{3});
        QVERIFY2(std::hypot(position1[0] - position0[0], position1[1] - position0[1],
                            position1[2] - position0[2]) > 1e3,
                 qPrintable(text(position0) + QStringLiteral(" -> ") + text(position1)));
    }

    // The linkage dialog offers SCDynamics to OrbitalElements; the binding steers its six
    // elements, fires UpdateStateVector through one adapter each, and comes back with the layout.
    void orbitalElementsBindTheSixElements() {
        SimulationWorker* worker = window_->worker();
        LinkageDialog dialog(*worker->simulator(), window_->bindings()->factory());
        dialog.setWidgetFilter(QStringLiteral("OrbitalElements"));
        QStringList listed;
        for (int i = 0; i < dialog.fieldList()->count(); ++i) {
            listed << dialog.fieldList()->item(i)->text();
        }
        QVERIFY2(listed.contains(QStringLiteral("SCDynamics")), qPrintable(listed.join(',')));
        dialog.selectField(QStringLiteral("SCDynamics"));
        const BindingSpec spec = dialog.spec();
        QCOMPARE(spec.fieldPath, QStringLiteral("SCDynamics"));
        QCOMPARE(spec.widgetType, QStringLiteral("OrbitalElements"));
        QVERIFY(spec.useAdapter);
        QCOMPARE(spec.trigger, QStringLiteral("SCDynamics.UpdateStateVector"));
        // A field chosen next does not keep the adapter the model turned on.
        dialog.setWidgetFilter(QString());
        dialog.selectField(QStringLiteral("SCDynamics.SCDyn_P_Inclination"));
        QVERIFY(!dialog.spec().useAdapter);
        QVERIFY(dialog.spec().trigger.isEmpty());
        dialog.selectField(QStringLiteral("SCDynamics"));
        QCOMPARE(dialog.spec().widgetType, QStringLiteral("OrbitalElements"));
        QVERIFY(dialog.spec().useAdapter);

        QString reason;
        FieldBinding* binding = window_->bindings()->bind(spec, &reason);
        QVERIFY2(binding, qPrintable(reason));
        QVERIFY(binding->isModelBinding());
        const QStringList six{QStringLiteral("SCDynamics.SCDyn_P_SemiMajorAxis"),
                              QStringLiteral("SCDynamics.SCDyn_P_Eccentricity"),
                              QStringLiteral("SCDynamics.SCDyn_P_Inclination"),
                              QStringLiteral("SCDynamics.SCDyn_P_RAAN"),
                              QStringLiteral("SCDynamics.SCDyn_P_ArgPerigee"),
                              QStringLiteral("SCDynamics.SCDyn_P_MeanAnomaly")};
        QCOMPARE(binding->fieldPaths(), six);
        QCOMPARE(binding->adapterNames().size(), 6);
        auto* orbit = qobject_cast<widgets::OrbitalElementsWidget*>(binding->widget());
        QVERIFY(orbit);
        QTRY_VERIFY(orbit->isVisible() && orbit->width() > 100);
        // The widget shows the scenario's orbit (700 km, 98.2 deg).
        QTRY_VERIFY(std::abs(orbit->value().semiMajorAxis - 7078137.0) < 1e-6);
        QVERIFY(std::abs(orbit->value().inclination - 1.7139133254584316) < 1e-12);

        // The spacecraft is at the ascending node (M = omega = 0): a new inclination turns its
        // velocity, not its position.
        const std::vector<double> velocity0 =
            kernelNumbers(*worker, QStringLiteral("SCDynamics.SCDyn_Y_Velocity_J"));
        QSignalSpy commands(binding, &FieldBinding::commandSent);
        field(orbit, "inclination")->setValue(60.0);  // a committed field: one element
        QTRY_COMPARE(testing::kernelValue(*worker, "SCDynamics.SCDyn_P_Inclination").toDouble(),
                     orbit->value().inclination);
        // One command, to the inclination's adapter; the others keep their value.
        QCOMPARE(commands.count(), 1);
        const auto command = commands.front().front().value<SteeringCommand>();
        QCOMPARE(QString::fromStdString(command.target),
                 QLatin1Char('@') + binding->adapterNames().at(2));
        QCOMPARE(testing::kernelValue(*worker, "SCDynamics.SCDyn_P_SemiMajorAxis").toDouble(),
                 7078137.0);
        // The adapter fired UpdateStateVector: the spacecraft is on the new orbit.
        const std::vector<double> velocity1 =
            kernelNumbers(*worker, QStringLiteral("SCDynamics.SCDyn_Y_Velocity_J"));
        QCOMPARE(velocity1.size(), std::size_t{3});
        QVERIFY2(std::hypot(velocity1[0] - velocity0[0], velocity1[1] - velocity0[1],
                            velocity1[2] - velocity0[2]) > 100.0,
                 qPrintable(text(velocity0) + QStringLiteral(" -> ") + text(velocity1)));

        // Saved with the layout as the model path, and restored.
        window_->close();
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline")));
        QCOMPARE(window_->bindings()->bindings().size(), std::size_t{1});
        FieldBinding* restored = window_->bindings()->bindings().front();
        QCOMPARE(restored->spec().fieldPath, QStringLiteral("SCDynamics"));
        QCOMPARE(restored->spec().trigger, QStringLiteral("SCDynamics.UpdateStateVector"));
        QCOMPARE(restored->fieldPaths(), six);
    }

    // Without adapters a model binding sends the changed element, then the trigger command; a
    // drag of the perigee is one gesture and one undo entry.
    void orbitalDragIsOneUndoEntry() { dragPerigeeAndUndo(false); }
    // Through the thesis's adapters (one per element, each triggering UpdateStateVector), undo
    // sends the adapter its input from before the drag, which recomputes the state vector too.
    void orbitalDragThroughAdaptersIsUndone() { dragPerigeeAndUndo(true); }

    void refusesAWidgetWithoutTheContract() {
        widgets::WidgetFactory factory;
        factory.registerType({QStringLiteral("Plain"),
                              QStringLiteral("A widget without steeringValue"),
                              {{widgets::ValueKind::Double, 1, {}}},
                              [](QWidget* parent) { return new QWidget(parent); }});
        BindingSpec spec;
        spec.fieldPath = QStringLiteral("SunIrradiance.SunIrr_P_SolarConstant");
        spec.widgetType = QStringLiteral("Plain");
        QString reason;
        QVERIFY(!FieldBinding::create(*window_->worker(), *window_->steering(), factory, spec,
                                      nullptr, &reason));
        QVERIFY2(reason.contains(QStringLiteral("USER property")), qPrintable(reason));
        QVERIFY2(reason.contains(QStringLiteral("Plain")), qPrintable(reason));
        // And a model for a widget that steers one field.
        spec.fieldPath = QStringLiteral("SCDynamics");
        spec.widgetType = QStringLiteral("Knob");
        QVERIFY(!window_->bindings()->bind(spec, &reason));
        QVERIFY2(reason.contains(QStringLiteral("model")), qPrintable(reason));
    }

  private:
    void dragPerigeeAndUndo(bool adapters) {
        SimulationWorker* worker = window_->worker();
        BindingSpec spec;
        spec.fieldPath = QStringLiteral("SCDynamics");
        spec.widgetType = QStringLiteral("OrbitalElements");
        spec.useAdapter = adapters;
        QString reason;
        FieldBinding* binding = window_->bindings()->bind(spec, &reason);
        QVERIFY2(binding, qPrintable(reason));
        QCOMPARE(binding->spec().trigger, QStringLiteral("SCDynamics.UpdateStateVector"));
        auto* orbit = qobject_cast<widgets::OrbitalElementsWidget*>(binding->widget());
        QTRY_VERIFY(orbit->isVisible() && orbit->width() > 100);
        QTRY_VERIFY(std::abs(orbit->value().semiMajorAxis - 7078137.0) < 1e-6);
        QUndoStack* undo = window_->undoStack();
        const int entries = undo->count();
        const std::vector<double> position0 =
            kernelNumbers(*worker, QStringLiteral("SCDynamics.SCDyn_Y_Position_J"));
        QSignalSpy commands(binding, &FieldBinding::commandSent);

        const QPointF focus = orbit->focusPosition();
        const QPointF perigee = orbit->perigeePosition();
        const QPointF arm = perigee - focus;
        mouse(orbit, QEvent::MouseButtonPress, perigee, Qt::LeftButton);
        QVERIFY(orbit->isDragging());
        QPointF at = perigee;
        for (int i = 1; i <= 10; ++i) {  // a quarter turn round the focus
            const double turn = -0.05 * std::numbers::pi * i;
            at = focus + QPointF(arm.x() * std::cos(turn) - arm.y() * std::sin(turn),
                                 arm.x() * std::sin(turn) + arm.y() * std::cos(turn));
            mouse(orbit, QEvent::MouseMove, at, Qt::LeftButton);
            QTest::qWait(20);
        }
        mouse(orbit, QEvent::MouseButtonRelease, at, Qt::NoButton);
        const double perigeeArgument = orbit->value().argumentOfPerigee;
        QVERIFY(std::abs(perigeeArgument) > 0.5);
        QTRY_COMPARE(testing::kernelValue(*worker, "SCDynamics.SCDyn_P_ArgPerigee").toDouble(),
                     perigeeArgument);
        // Only the argument of perigee and the trigger went out (the adapter carries it).
        QVERIFY(commands.count() >= (adapters ? 1 : 2));
        for (const QList<QVariant>& sent : commands) {
            const auto command = sent.front().value<SteeringCommand>();
            if (adapters) {
                QVERIFY2(command.target.rfind('@', 0) == 0, command.target.c_str());
                continue;
            }
            QVERIFY2(command.target == "SCDynamics.SCDyn_P_ArgPerigee" ||
                         (command.action == SteeringAction::Trigger &&
                          command.target == "SCDynamics.UpdateStateVector"),
                     command.target.c_str());
        }
        if (!adapters) {
            const auto last = commands.back().front().value<SteeringCommand>();
            QVERIFY(last.action == SteeringAction::Trigger);
        }
        const std::vector<double> position1 =
            kernelNumbers(*worker, QStringLiteral("SCDynamics.SCDyn_Y_Position_J"));
        QVERIFY(std::hypot(position1[0] - position0[0], position1[1] - position0[1],
                           position1[2] - position0[2]) > 1e3);
        QTRY_COMPARE(undo->count(), entries + 1);
        undo->undo();
        QTRY_COMPARE(testing::kernelValue(*worker, "SCDynamics.SCDyn_P_ArgPerigee").toDouble(),
                     0.0);
        // The state vector was computed again from the elements as they were (held: same time).
        QTRY_VERIFY_WITH_TIMEOUT(
            [&] {
                const auto p =
                    kernelNumbers(*worker, QStringLiteral("SCDynamics.SCDyn_Y_Position_J"));
                return std::hypot(p[0] - position0[0], p[1] - position0[1], p[2] - position0[2]) <
                       1e-3;
            }(),
            5000);
    }

    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(BindingTest)
#include "test_gui_binding.moc"
