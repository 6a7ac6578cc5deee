// The workbench end to end on the small testing scenario: open, run, hold, step; edit and force
// a field in the tree and see the kernel's value; a refused value shows its error and changes
// nothing; the console; undo; the event log; the layout kept per scenario.

#include <QCompleter>
#include <QDockWidget>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTreeView>
#include <QUndoStack>

#include "app/gui/simulation_status.h"
#include "gui_test_support.h"
#include "views/console_panel.h"
#include "views/event_log_model.h"
#include "views/event_log_panel.h"
#include "views/model_tree_model.h"
#include "views/model_tree_panel.h"

using namespace leme;
using namespace leme::gui;
using leme::views::ModelTreeModel;

class WorkbenchTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
    }

    void init() {
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("testing")));
    }

    void cleanup() { window_.reset(); }

    void opensTheTree() {
        ModelTreeModel* tree = window_->treeModel();
        QVERIFY(tree->rowCount() >= 5);
        const QModelIndex mass = tree->indexOfPath(QStringLiteral("Spring.Osc_P_Mass"));
        QVERIFY(mass.isValid());
        QCOMPARE(tree->data(mass.siblingAtColumn(ModelTreeModel::UnitColumn)).toString(),
                 QStringLiteral("kg"));
        QTRY_COMPARE(tree->valueTextOf(mass), QStringLiteral("1"));
        // Vectors expand to elements, each addressable.
        const QModelIndex rate = tree->indexOfPath(QStringLiteral("Body.Spin_P_Rate_B"));
        QCOMPARE(tree->rowCount(rate), 3);
        QCOMPARE(tree->pathOf(tree->index(2, 0, rate)), QStringLiteral("Body.Spin_P_Rate_B[2]"));
        // Composite children are nested under their parent.
        QVERIFY(tree->indexOfPath(QStringLiteral("Chain/G1")).isValid());
        QCOMPARE(tree->indexOfPath(QStringLiteral("Chain/G1")).parent(),
                 tree->indexOfPath(QStringLiteral("Chain")));
    }

    void runsHoldsAndSteps() {
        SimulationWorker* worker = window_->worker();
        window_->runHoldAction()->trigger();
        QTRY_COMPARE(worker->state(), SimulatorState::Executing);
        QTRY_VERIFY(worker->frame().simulationTime > secondsToNanoseconds(1.0));
        window_->runHoldAction()->trigger();
        QTRY_COMPARE(worker->state(), SimulatorState::Standby);
        QTest::qWait(100);
        const Nanoseconds held = worker->frame().simulationTime;
        QTest::qWait(200);
        QCOMPARE(worker->frame().simulationTime, held);
        window_->stepAction()->trigger();
        QTRY_VERIFY(worker->frame().simulationTime > held);
        QVERIFY(worker->frame().simulationTime <= held + secondsToNanoseconds(0.1));
        QTRY_COMPARE(worker->state(), SimulatorState::Standby);
        QVERIFY(window_->logPanel()->model()->rowCount() > 0);
    }

    void editsAndForcesInTheTree() {
        ModelTreeModel* tree = window_->treeModel();
        SimulationWorker* worker = window_->worker();
        const QModelIndex mass = tree->indexOfPath(QStringLiteral("Spring.Osc_P_Mass"));
        QVERIFY(
            tree->setData(mass.siblingAtColumn(ModelTreeModel::ValueColumn), QStringLiteral("4")));
        QTRY_COMPARE(tree->valueTextOf(mass), QStringLiteral("4"));
        QCOMPARE(testing::kernelValue(*worker, "Spring.Osc_P_Mass"), QStringLiteral("4"));

        const QModelIndex element = tree->indexOfPath(QStringLiteral("Body.Spin_P_Rate_B[2]"));
        tree->steer(element, SteeringAction::Force, QStringLiteral("0.5"));
        QTRY_VERIFY(tree->isForced(element));
        bool forced = false;
        QCOMPARE(testing::kernelValue(*worker, "Body.Spin_P_Rate_B", &forced),
                 QStringLiteral("[0,0,0.5]"));
        QVERIFY(forced);
        QVERIFY(
            tree->data(element.siblingAtColumn(ModelTreeModel::ForcedColumn)).toString().size() >
            0);
        QVERIFY(tree->data(element, Qt::FontRole).value<QFont>().bold());

        tree->steer(element, SteeringAction::Unforce);
        QTRY_VERIFY(!tree->isForced(element));
        QCOMPARE(testing::kernelValue(*worker, "Body.Spin_P_Rate_B", &forced),
                 QStringLiteral("[0,0,0.1]"));
        QVERIFY(!forced);

        // Undo sends the inverse command: the previous value comes back.
        QVERIFY(window_->undoStack()->canUndo());
        window_->undoStack()->undo();  // unforce -> force 0.5 again
        QTRY_VERIFY(tree->isForced(element));
    }

    void aRefusedValueShowsItsErrorAndChangesNothing() {
        ModelTreeModel* tree = window_->treeModel();
        SimulationWorker* worker = window_->worker();
        const QModelIndex mass = tree->indexOfPath(QStringLiteral("Spring.Osc_P_Mass"));
        QSignalSpy answered(tree, &ModelTreeModel::steeringAnswered);
        tree->setData(mass.siblingAtColumn(ModelTreeModel::ValueColumn), QStringLiteral("-1"));
        QTRY_COMPARE(answered.size(), 1);
        QCOMPARE(answered.front().at(1).toBool(), false);
        const QString refusal = tree->refusalOf(mass);
        qInfo() << "kernel refusal:" << refusal;
        QVERIFY(!refusal.isEmpty());
        QCOMPARE(tree->data(mass, Qt::ToolTipRole).toString(), refusal);
        QVERIFY(tree->data(mass, Qt::ForegroundRole).isValid());
        QCOMPARE(testing::kernelValue(*worker, "Spring.Osc_P_Mass"), QStringLiteral("1"));

        // Text that is not a value at all never reaches the kernel, and says why.
        tree->setData(mass.siblingAtColumn(ModelTreeModel::ValueColumn), QStringLiteral("[1,"));
        QTRY_COMPARE(answered.size(), 2);
        QVERIFY(!tree->refusalOf(mass).isEmpty());
        QCOMPARE(testing::kernelValue(*worker, "Spring.Osc_P_Mass"), QStringLiteral("1"));

        // A value the kernel accepts clears the refusal.
        tree->setData(mass.siblingAtColumn(ModelTreeModel::ValueColumn), QStringLiteral("2"));
        QTRY_VERIFY(tree->refusalOf(mass).isEmpty());
    }

    void consoleTakesJournalCommands() {
        views::ConsolePanel* console = window_->console();
        console->execute(QStringLiteral("force Sensor.Gain_P_Gain 3"));
        QTRY_VERIFY(console->output()->toPlainText().contains(QStringLiteral("ok")));
        bool forced = false;
        QCOMPARE(testing::kernelValue(*window_->worker(), "Sensor.Gain_P_Gain", &forced),
                 QStringLiteral("3"));
        QVERIFY(forced);
        console->execute(QStringLiteral("set Nowhere.Nothing 1"));
        QTRY_VERIFY(console->output()->toPlainText().contains(QStringLiteral("refused")));
        console->execute(QStringLiteral("unforce Sensor.Gain_P_Gain 3"));
        QTRY_VERIFY(console->output()->toPlainText().contains(QStringLiteral("takes no value")));
        // Paths complete after the command word.
        console->completer()->setCompletionPrefix(QStringLiteral("force Spring.Osc_P_M"));
        QCOMPARE(console->completer()->currentCompletion(),
                 QStringLiteral("force Spring.Osc_P_Mass"));
    }

    void filtersTheTreeByName() {
        views::ModelTreePanel* panel = window_->treePanel();
        panel->filterEdit()->setText(QStringLiteral("Osc_P_Mass"));
        QAbstractItemModel* shown = panel->view()->model();
        QCOMPARE(shown->rowCount(), 1);  // only Spring keeps a match
        QCOMPARE(shown->rowCount(shown->index(0, 0)), 1);
        panel->filterEdit()->clear();
        QVERIFY(shown->rowCount() >= 5);
    }

    void keepsTheLayoutPerScenario() {
        auto* console = window_->findChild<QDockWidget*>(QStringLiteral("ConsoleDock"));
        QVERIFY(console);
        console->hide();
        window_->close();  // saves the layout of this scenario
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("testing")));
        console = window_->findChild<QDockWidget*>(QStringLiteral("ConsoleDock"));
        QVERIFY(console->isHidden());
        console->show();
    }

  private:
    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(WorkbenchTest)
#include "test_gui_workbench.moc"
