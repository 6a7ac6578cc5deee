// The workbench's one steering path (issue 14): the console, the model tree and a bound widget
// all steer through the SteeringController, each gesture is one undo entry (a 3-second drag
// included), and steering during the playback of a recorded session is refused with the reason.

#include <QMouseEvent>
#include <QSignalSpy>
#include <QUndoStack>
#include <cmath>

#include "app/gui/binding/binding_manager.h"
#include "app/gui/binding/field_binding.h"
#include "app/gui/history/session_controller.h"
#include "app/gui/steering/steering_controller.h"
#include "app/gui/user_layouts.h"
#include "gui_test_support.h"
#include "views/console_panel.h"
#include "views/model_tree_model.h"
#include "widgets/knob_widget.h"

using namespace leme;
using namespace leme::gui;
using leme::gui::binding::BindingSpec;
using leme::gui::binding::FieldBinding;
using leme::gui::testing::mouse;

namespace {

double value(SimulationWorker& worker, const std::string& path, bool* forced = nullptr) {
    return testing::kernelValue(worker, path, forced).toDouble();
}

}  // namespace

class SteeringTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // Mesa, if GL is found (gui_test_support.h)
    }

    void init() {
        gui::UserLayouts::instance().remove(QStringLiteral("layouts"));
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline")));
    }

    void cleanup() { window_.reset(); }

    void theConsoleAndTheTreeAreUndoable() {
        SimulationWorker& worker = *window_->worker();
        QUndoStack* undo = window_->undoStack();
        const double width = value(worker, "SAG1.SAG_P_Width");
        window_->console()->execute(QStringLiteral("set SAG1.SAG_P_Width 1.75"));
        QTRY_COMPARE(value(worker, "SAG1.SAG_P_Width"), 1.75);
        QTRY_COMPARE(undo->count(), 1);
        undo->undo();
        QTRY_COMPARE(value(worker, "SAG1.SAG_P_Width"), width);

        views::ModelTreeModel* tree = window_->treeModel();
        const QModelIndex row = tree->indexOfPath(QStringLiteral("SAG1.SAG_P_Height"));
        const double height = value(worker, "SAG1.SAG_P_Height");
        QVERIFY(tree->setData(row.siblingAtColumn(views::ModelTreeModel::ValueColumn),
                              QStringLiteral("0.6")));
        QTRY_COMPARE(value(worker, "SAG1.SAG_P_Height"), 0.6);
        QTRY_COMPARE(undo->count(), 1);  // the console's entry was undone and is replaced
        undo->undo();
        QTRY_COMPARE(value(worker, "SAG1.SAG_P_Height"), height);

        // An unlink has no undo (it would need the link it removed); a link undoes to its
        // unlink, which the kernel then accepts.
        window_->console()->execute(QStringLiteral("unlink Monitor.Mon_U_TrueSun_B"));
        window_->console()->execute(
            QStringLiteral("link Sun_J2BF.FrameRot_Y_Vector_B -> Monitor.Mon_U_TrueSun_B"));
        QTRY_COMPARE(undo->index(), 1);
        QCOMPARE(undo->count(), 1);  // the push dropped the undone entries
        QCOMPARE(undo->text(0), QStringLiteral("link Sun_J2BF.FrameRot_Y_Vector_B -> "
                                               "Monitor.Mon_U_TrueSun_B"));
        QSignalSpy answers(window_->steering(), &SteeringController::answered);
        undo->undo();
        QTRY_COMPARE(answers.count(), 1);
        QVERIFY(answers.front().at(1).toBool());
    }

    void aThreeSecondDragIsOneUndoEntry() {
        SimulationWorker& worker = *window_->worker();
        BindingSpec spec;
        spec.fieldPath = QStringLiteral("BaptaController.Bapta_Y_CommandedAngle");
        spec.widgetType = QStringLiteral("Knob");
        spec.force = true;
        QString reason;
        FieldBinding* binding = window_->bindings()->bind(spec, &reason);
        QVERIFY2(binding, qPrintable(reason));
        auto* knob = qobject_cast<widgets::KnobWidget*>(binding->widget());
        QTRY_VERIFY(knob->isVisible() && knob->width() > 60 && knob->height() > 60);
        window_->runHoldAction()->trigger();
        QTRY_COMPARE(worker.state(), SimulatorState::Executing);

        // 30 moves 100 ms apart while the run goes on: many commands, one gesture.
        double angle = 45.0;
        mouse(knob, QEvent::MouseButtonPress, knob->pointAt(angle), Qt::LeftButton);
        for (int i = 0; i < 30; ++i) {
            angle += 3.0;
            mouse(knob, QEvent::MouseMove, knob->pointAt(angle), Qt::LeftButton);
            QTest::qWait(100);
        }
        mouse(knob, QEvent::MouseButtonRelease, knob->pointAt(angle), Qt::NoButton);
        const double last = knob->value();
        QTRY_COMPARE(value(worker, "BaptaController.Bapta_Y_CommandedAngle"), last);
        QVERIFY2(binding->commandsSent() > 3, qPrintable(QString::number(binding->commandsSent())));
        QTRY_COMPARE(window_->undoStack()->count(), 1);

        // Undone, the force goes (the angle was not forced before the drag); redone, the last
        // value of the drag is forced again.
        window_->undoStack()->undo();
        bool forced = true;
        QTRY_VERIFY((value(worker, "BaptaController.Bapta_Y_CommandedAngle", &forced), !forced));
        window_->undoStack()->redo();
        QTRY_VERIFY((value(worker, "BaptaController.Bapta_Y_CommandedAngle", &forced), forced));
        QCOMPARE(value(worker, "BaptaController.Bapta_Y_CommandedAngle"), last);
        window_->runHoldAction()->trigger();
        QTRY_COMPARE(worker.state(), SimulatorState::Standby);
    }

    void steeringDuringPlaybackIsRefusedWithTheReason() {
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, testing::scenarioPath("testing")));
        SessionController* sessions = window.sessions();
        SimulationWorker& worker = *window.worker();
        QTemporaryDir work;
        sessions->record(QDir(work.path()).filePath(QStringLiteral("session")),
                         QStringLiteral("run"));
        QTRY_COMPARE(sessions->mode(), SessionController::Mode::Recording);
        worker.runUntil(secondsToNanoseconds(1.0));
        QTRY_VERIFY_WITH_TIMEOUT(worker.frame().simulationTime >= secondsToNanoseconds(1.0) &&
                                     worker.state() != SimulatorState::Executing,
                                 30000);
        sessions->select(QStringLiteral("0"));
        QTRY_COMPARE(sessions->mode(), SessionController::Mode::Playback);
        QTRY_VERIFY(window.steering()->inPlayback());

        QSignalSpy refused(window.steering(), &SteeringController::refusedInPlayback);
        const int entries = window.undoStack()->count();
        window.console()->execute(QStringLiteral("set Spring.Osc_P_Mass 4"));
        QCOMPARE(refused.count(), 1);
        QVERIFY(refused.front().front().toString().contains(QStringLiteral("Branch here")));
        QCOMPARE(window.undoStack()->count(), entries);
        QTest::qWait(200);
        QCOMPARE(value(worker, "Spring.Osc_P_Mass"), 1.0);  // the viewer was not steered
    }

  private:
    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(SteeringTest)
#include "test_gui_steering.moc"
