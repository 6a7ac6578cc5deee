// Issue 7's binding on the baseline scenario: a widget type that cannot steer a field is refused
// with the factory's reason; a Vector3D widget forcing the Sun position moves the Sun in the
// kernel; a knob forcing the BAPTA commanded angle turns the solar array; dragging sends at most
// one command per frame and always the value on release; bindings come back with the scenario.

#include <QComboBox>
#include <QDockWidget>
#include <QListWidget>
#include <QMouseEvent>
#include <QStringList>
#include <cmath>
#include <numbers>

#include "app/gui/binding/binding_manager.h"
#include "app/gui/binding/field_binding.h"
#include "app/gui/binding/linkage_dialog.h"
#include "gui_test_support.h"
// The widgets library uses Qt's keywords; the GUI targets are built with QT_NO_KEYWORDS.
#define signals Q_SIGNALS
#define slots Q_SLOTS
#include "widgets/knob_widget.h"
#include "widgets/vector3d_widget.h"
#undef signals
#undef slots

using namespace leme;
using namespace leme::gui;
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

void mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent event(type, at, w->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &event);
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
    }

    void init() {
        QSettings().remove(QStringLiteral("layouts"));  // each test starts with no bindings saved
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline")));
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
        BindingSpec spec;
        spec.fieldPath = QStringLiteral("BaptaController.Bapta_Y_CommandedAngle");
        spec.widgetType = QStringLiteral("Knob");
        spec.force = true;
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
        BindingSpec spec;
        spec.fieldPath = QStringLiteral("BaptaController.Bapta_Y_CommandedAngle");
        spec.widgetType = QStringLiteral("Knob");
        spec.force = true;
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
            binding->sentAtSerials().begin() + static_cast<std::ptrdiff_t>(sentBefore),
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

    void bindingsComeBackWithTheScenario() {
        BindingSpec spec;
        spec.fieldPath = QStringLiteral("BaptaController.Bapta_Y_CommandedAngle");
        spec.widgetType = QStringLiteral("Knob");
        spec.force = true;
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

  private:
    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(BindingTest)
#include "test_gui_binding.moc"
