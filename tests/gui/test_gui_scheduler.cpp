// The scheduler panel (issue 17, thesis 6.13, Fig 6.61), on the baseline. References: the
// kernel's own Task::thread, pending event and journal, read on the simulation thread. Dragging a
// task to another lane, or to the "new thread" lane, sends `assign`: the kernel runs the task on
// that thread (making thread 1) and journals `assign TASK N`; editing a period in place sends
// `reschedule`: the kernel's event takes the period, bad text is refused with the reason and
// nothing sent; undo puts back the thread, or the period and phase, the kernel had; during
// playback the panel's commands are refused with the reason. The plot keeps the scheduler's
// definitions (an instant's wall time holds every thread's busy time in it).
// LEME_SCHEDULER_GRAB=FILE saves the panel with two threads; LEME_SCHEDULER_PICTURE=FILE takes
// the guide's picture (docs/guide/images/case-11-scheduler.png, under xvfb-run).

#include <QAbstractSeries>
#include <QChart>
#include <QDockWidget>
#include <QLineEdit>
#include <QPointer>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTableWidget>
#include <QUndoStack>

#include "app/gui/history/session_controller.h"
#include "app/gui/scheduler/scheduler_feature.h"
#include "app/gui/scheduler/scheduler_panel.h"
#include "app/gui/scheduler/scheduler_plot.h"
#include "app/gui/scheduler/scheduler_reading.h"
#include "app/gui/scheduler/thread_lane.h"
#include "app/gui/scheduler/thread_lanes.h"
#include "app/gui/steering/steering_controller.h"
#include "app/gui/user_layouts.h"
#include "gui_test_support.h"

using namespace leme;
using namespace leme::gui;
using leme::gui::scheduler::SchedulerPanel;
using leme::gui::scheduler::ThreadLane;
using leme::gui::testing::mouse;

namespace {

// What the kernel itself says of a task: its thread, its period and next time (-1: none).
struct KernelTask {
    int thread = -1;
    Nanoseconds period = -1;
    Nanoseconds next = -1;
    int threads = 0;
    QString journaled;  // the journal's last command ("assign AlbedoMain 1")
};

KernelTask kernelTask(SimulationWorker& worker, const std::string& name) {
    auto out = std::make_shared<KernelTask>();
    bool answered = false;
    worker.runTask(
        [out, name](Simulator& sim) {
            const Task* task = sim.scheduler().findTask(name);
            if (!task) return Result::failure("no task " + name);
            out->thread = static_cast<int>(task->thread);
            out->threads = static_cast<int>(sim.scheduler().threadCount());
            if (!sim.journal().empty()) {
                const SteeringCommand& last = sim.journal().back().command;
                out->journaled = QString::fromLatin1(steeringActionName(last.action)) +
                                 QLatin1Char(' ') + QString::fromStdString(last.argumentsText());
            }
            for (const ScheduledEvent& e : sim.scheduler().pending()) {
                if (e.task == task) {
                    out->period = e.period;
                    out->next = e.nextTime;
                }
            }
            return Result::success();
        },
        [&answered](const Result&) { answered = true; });
    if (!QTest::qWaitFor([&answered] { return answered; }, 5000)) out->thread = -2;  // no answer
    return *out;
}

// Drags `task` from its lane onto `to` as a hand does: press on its row, move with the button
// held over the other lane, release there (the events go where Qt's mouse grab sends them: to
// the widget pressed on).
// `onto`, when given, is the task whose row it is released over (else the lane's middle).
void drag(ThreadLane* from, const QString& task, ThreadLane* to, const QString& onto = {}) {
    // As a hand would, with the lane scrolled into view first: a lane out of view takes no drop.
    for (QWidget* w = to->parentWidget(); w; w = w->parentWidget()) {
        if (auto* scroll = qobject_cast<QScrollArea*>(w)) scroll->ensureWidgetVisible(to, 0, 0);
    }
    QWidget* surface = from->dragSurface();
    const QPoint start = from->taskRect(task).center();
    const QPoint target =
        onto.isEmpty() ? surface->mapFromGlobal(to->mapToGlobal(to->rect().center()))
                       : surface->mapFromGlobal(
                             to->table()->viewport()->mapToGlobal(to->taskRect(onto).center()));
    mouse(surface, QEvent::MouseButtonPress, start, Qt::LeftButton);
    mouse(surface, QEvent::MouseMove, start + QPoint(12, 0), Qt::LeftButton);
    mouse(surface, QEvent::MouseMove, target, Qt::LeftButton);
    mouse(surface, QEvent::MouseButtonRelease, target, Qt::NoButton);
}

bool runTo(SimulationWorker& worker, double seconds) {
    worker.runUntil(secondsToNanoseconds(seconds));
    return QTest::qWaitFor(
        [&] {
            return worker.frame().simulationTime >= secondsToNanoseconds(seconds) &&
                   worker.state() != SimulatorState::Executing;
        },
        60000);
}

}  // namespace

class SchedulerPanelTest : public QObject {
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
        window_->resize(1600, 1000);
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline")));
        auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("SchedulerDock"));
        QVERIFY(dock);
        dock->show();
        dock->raise();
        panel_ = window_->feature<scheduler::SchedulerFeature>()->panel();
        panel_->tabs()->setCurrentIndex(0);
        QTRY_VERIFY(panel_->isVisible() && panel_->lanes()->lane(0) &&
                    panel_->lanes()->lane(0)->taskNames().contains(QStringLiteral("AlbedoSC")));
    }

    void cleanup() {
        panel_ = nullptr;
        window_.reset();
    }

    void draggingATaskAssignsItAndUndoPutsItBack() {
        SimulationWorker& worker = *window_->worker();
        QUndoStack* undo = window_->undoStack();
        scheduler::ThreadLanes* lanes = panel_->lanes();
        QCOMPARE(lanes->threadCount(), 1);  // the baseline runs on the simulation thread
        QCOMPARE(kernelTask(worker, "AlbedoMain").thread, 0);

        // To "new thread": the kernel makes thread 1 and runs AlbedoMain there.
        QSignalSpy answers(window_->steering(), &SteeringController::answered);
        drag(lanes->lane(0), QStringLiteral("AlbedoMain"), lanes->newThreadLane());
        QTRY_COMPARE(answers.count(), 1);
        QVERIFY2(answers.front().at(1).toBool(), qPrintable(answers.front().at(2).toString()));
        QCOMPARE(answers.front().front().value<SteeringCommand>().argumentsText(),
                 std::string("AlbedoMain 1"));
        QCOMPARE(kernelTask(worker, "AlbedoMain").thread, 1);
        QCOMPARE(kernelTask(worker, "AlbedoMain").threads, 2);
        QCOMPARE(kernelTask(worker, "AlbedoMain").journaled, QStringLiteral("assign AlbedoMain 1"));
        QTRY_COMPARE(lanes->threadCount(), 2);
        QTRY_VERIFY(lanes->lane(1)->taskNames() == QStringList{QStringLiteral("AlbedoMain")});
        QVERIFY(!lanes->lane(0)->taskNames().contains(QStringLiteral("AlbedoMain")));

        // To another lane: AlbedoSC joins it.
        drag(lanes->lane(0), QStringLiteral("AlbedoSC"), lanes->lane(1));
        QTRY_COMPARE(kernelTask(worker, "AlbedoSC").thread, 1);
        QTRY_COMPARE(lanes->lane(1)->taskNames(),
                     (QStringList{QStringLiteral("AlbedoMain"), QStringLiteral("AlbedoSC")}));
        QCOMPARE(undo->count(), 2);
        QCOMPARE(undo->text(1), QStringLiteral("assign AlbedoSC 1"));
        // A drop on its own lane is no move: nothing is sent.
        drag(lanes->lane(1), QStringLiteral("AlbedoSC"), lanes->lane(1));
        QTest::qWait(300);
        QCOMPARE(undo->count(), 2);
        // Nor onto another task of its lane: the order within a thread is the schedule's, and
        // the panel says why instead of reordering.
        drag(lanes->lane(1), QStringLiteral("AlbedoSC"), lanes->lane(1),
             QStringLiteral("AlbedoMain"));
        QTRY_VERIFY(panel_->message().contains(QStringLiteral("schedule order")));
        QCOMPARE(undo->count(), 2);
        QCOMPARE(lanes->lane(1)->taskNames(),
                 (QStringList{QStringLiteral("AlbedoMain"), QStringLiteral("AlbedoSC")}));

        // Running with two threads: the plot's points (means between two readings) keep the
        // scheduler's definitions, an instant's wall time at least each thread's busy time in it.
        // A point a second (SchedulerPanel::kPlotMs), the last of each run at its end time.
        auto plotted = [this] { return panel_->plot()->points(QStringLiteral("Whole instant")); };
        for (int run = 1; run <= 5; ++run) {
            const double end = run * 5.0;
            QVERIFY(runTo(worker, end));
            QTRY_VERIFY_WITH_TIMEOUT(!plotted().isEmpty() && plotted().back().x() >= end, 5000);
        }
        const QList<QPointF> instant = panel_->plot()->points(QStringLiteral("Whole instant"));
        const QList<QPointF> thread1 = panel_->plot()->points(QStringLiteral("Thread 1"));
        QVERIFY2(instant.size() >= 5, qPrintable(QString::number(instant.size())));
        QCOMPARE(thread1.size(), instant.size());
        for (qsizetype i = 0; i < instant.size(); ++i) {
            QCOMPARE(thread1[i].x(), instant[i].x());
            QVERIFY(thread1[i].y() > 0.0);
            QVERIFY2(instant[i].y() >= thread1[i].y(),
                     qPrintable(QStringLiteral("%1 < %2").arg(instant[i].y()).arg(thread1[i].y())));
        }
        QVERIFY(!panel_->plot()->points(QStringLiteral("AlbedoSC")).isEmpty());
        if (const QString file = qEnvironmentVariable("LEME_SCHEDULER_GRAB"); !file.isEmpty()) {
            QVERIFY(panel_->grab().save(file));
        }

        // Undone, each goes back to the thread it left, the last first.
        undo->undo();
        QTRY_COMPARE(kernelTask(worker, "AlbedoSC").thread, 0);
        QCOMPARE(kernelTask(worker, "AlbedoMain").thread, 1);
        undo->undo();
        QTRY_COMPARE(kernelTask(worker, "AlbedoMain").thread, 0);
        QTRY_VERIFY(lanes->lane(1)->taskNames().isEmpty());
        undo->redo();
        QTRY_COMPARE(kernelTask(worker, "AlbedoMain").thread, 1);
    }

    void editingAPeriodReschedulesAndUndoPutsItBack() {
        SimulationWorker& worker = *window_->worker();
        QUndoStack* undo = window_->undoStack();
        const KernelTask before = kernelTask(worker, "Monitoring");
        QCOMPARE(before.period, secondsToNanoseconds(0.1));  // scenarios/baseline: period 0.1
        ThreadLane* lane = panel_->lanes()->lane(0);
        QTableWidget* table = lane->table();
        const int row = int(lane->taskNames().indexOf(QStringLiteral("Monitoring")));
        QVERIFY(row >= 0);
        QCOMPARE(table->item(row, ThreadLane::kPeriod)->text(), QStringLiteral("0.1"));

        // As a hand edits a cell: select it, F2 (the edit key), type, Return.
        auto edit = [&](const QString& text) {
            QTableWidgetItem* cell = table->item(row, ThreadLane::kPeriod);
            table->scrollToItem(cell);
            table->setCurrentItem(cell);
            QTest::keyClick(table, Qt::Key_F2);
            auto openEditor = [table]() -> QLineEdit* {
                for (QLineEdit* e : table->viewport()->findChildren<QLineEdit*>()) {
                    if (e->isVisible()) return e;  // not one closed before, awaiting deletion
                }
                return nullptr;
            };
            QTRY_VERIFY(openEditor());
            QLineEdit* editor = openEditor();
            editor->selectAll();
            QTest::keyClicks(editor, text);
            QTest::keyClick(editor, Qt::Key_Return);
            QTRY_VERIFY(!openEditor());
        };
        // Bad text: the reason shown, nothing sent.
        edit(QStringLiteral("fast"));
        QTRY_VERIFY(panel_->message().contains(QStringLiteral("expected a period")));
        QCOMPARE(undo->count(), 0);
        QCOMPARE(kernelTask(worker, "Monitoring").period, before.period);
        QTRY_COMPARE(table->item(row, ThreadLane::kPeriod)->text(), QStringLiteral("0.1"));

        edit(QStringLiteral("0.5"));
        QTRY_COMPARE(kernelTask(worker, "Monitoring").period, secondsToNanoseconds(0.5));
        QCOMPARE(kernelTask(worker, "Monitoring").journaled,
                 QStringLiteral("reschedule Monitoring 0.5"));
        QTRY_COMPARE(table->item(row, ThreadLane::kPeriod)->text(), QStringLiteral("0.5"));
        QVERIFY(panel_->message().isEmpty());
        QCOMPARE(undo->count(), 1);
        QCOMPARE(undo->text(0), QStringLiteral("reschedule Monitoring 0.5"));

        // Undone: the period it had, on the times it had (offset + k x 0.1 s).
        undo->undo();
        QTRY_COMPARE(kernelTask(worker, "Monitoring").period, before.period);
        const KernelTask after = kernelTask(worker, "Monitoring");
        QCOMPARE(after.next % after.period, before.next % before.period);
        QTRY_COMPARE(table->item(row, ThreadLane::kPeriod)->text(), QStringLiteral("0.1"));
    }

    void steeringFromThePanelIsRefusedDuringPlayback() {
        SessionController* sessions = window_->sessions();
        SimulationWorker& worker = *window_->worker();
        QTemporaryDir work;
        sessions->record(QDir(work.path()).filePath(QStringLiteral("session")),
                         QStringLiteral("run"));
        QTRY_COMPARE(sessions->mode(), SessionController::Mode::Recording);
        QVERIFY(runTo(worker, 1.0));
        sessions->select(QStringLiteral("0"));
        QTRY_COMPARE(sessions->mode(), SessionController::Mode::Playback);
        QTRY_VERIFY(window_->steering()->inPlayback());

        QSignalSpy refused(window_->steering(), &SteeringController::refusedInPlayback);
        const int entries = window_->undoStack()->count();
        drag(panel_->lanes()->lane(0), QStringLiteral("AlbedoMain"),
             panel_->lanes()->newThreadLane());
        QTRY_COMPARE(refused.count(), 1);
        QTRY_VERIFY(panel_->message().contains(QStringLiteral("Branch here")));
        panel_->reschedule(QStringLiteral("Monitoring"), QStringLiteral("0.5"));
        QTRY_COMPARE(refused.count(), 2);
        QCOMPARE(window_->undoStack()->count(), entries);
        QTest::qWait(200);
        QCOMPARE(kernelTask(worker, "AlbedoMain").thread, 0);
        QCOMPARE(kernelTask(worker, "Monitoring").period, secondsToNanoseconds(0.1));
    }

    // A branch or a restore rewrites the past: the plot's points go and its series stay, the same
    // objects (making them again was most of the plot's share of a branch). The first reading
    // of another scenario removes the series it does not name. A point is the mean since the
    // previous reading: (total now - total then) / (runs now - runs then).
    void thePlotKeepsItsSeriesWhenThePastIsRewritten() {
        scheduler::SchedulerPlot plot;
        auto reading = [](double t, const QStringList& tasks) {
            scheduler::SchedulerReading r;
            r.simulationTime = secondsToNanoseconds(t);
            const auto runs = static_cast<std::uint64_t>(t * 10.0);  // 10 instants a second
            r.instant = {runs, 0, 0, static_cast<std::int64_t>(runs) * 1000000};
            for (const QString& name : tasks) {
                scheduler::TaskReading task;
                task.name = name;
                task.timing = {runs, 0, 0, static_cast<std::int64_t>(runs) * 500000};  // 0.5 ms
                r.tasks.push_back(task);
            }
            return r;
        };
        auto series = [&plot](const QString& name) -> QAbstractSeries* {
            for (QAbstractSeries* s : plot.taskChart()->series())
                if (s->name() == name) return s;
            return nullptr;
        };
        const QStringList ab{QStringLiteral("A"), QStringLiteral("B")};
        plot.add(reading(1.0, ab));
        plot.add(reading(2.0, ab));
        QCOMPARE(plot.points(QStringLiteral("A")), QList<QPointF>{QPointF(2.0, 0.5)});
        const QPointer<QAbstractSeries> a = series(QStringLiteral("A"));  // null once deleted
        QVERIFY(a);

        plot.add(reading(0.5, ab));  // before the last reading: a branch
        QVERIFY(a);
        QCOMPARE(series(QStringLiteral("A")), a.data());
        QVERIFY(plot.points(QStringLiteral("A")).isEmpty());
        plot.add(reading(1.5, ab));
        QCOMPARE(plot.points(QStringLiteral("A")), QList<QPointF>{QPointF(1.5, 0.5)});
        QCOMPARE(plot.points(QStringLiteral("Whole instant")), QList<QPointF>{QPointF(1.5, 1.0)});

        plot.clear();  // another scenario
        plot.add(reading(1.0, {QStringLiteral("C")}));
        QVERIFY(!series(QStringLiteral("A")) && !series(QStringLiteral("B")));
        QVERIFY(series(QStringLiteral("C")));
        QCOMPARE(plot.taskChart()->series().size(), 1);
    }

    // Not a check: with LEME_SCHEDULER_PICTURE=FILE, the picture of the panel in the guide
    // (scenarios/performance with thesis.journal replayed, 120 s at 4x real time).
    void pictureOfThePerformanceScenario() {
        const QString file = qEnvironmentVariable("LEME_SCHEDULER_PICTURE");
        if (file.isEmpty()) QSKIP("LEME_SCHEDULER_PICTURE not set");
        MainWindow window;  // the scenario's own first screen (workbench.ini)
        window.show();
        QVERIFY(testing::openAndWait(window, testing::scenarioPath("performance")));
        window.replayJournal(testing::scenarioPath("performance/thesis.journal"));
        SimulationWorker& worker = *window.worker();
        worker.setSpeed(Speed{SpeedMode::Accelerated, 4.0});
        worker.runUntil(secondsToNanoseconds(125.0));
        QTRY_VERIFY_WITH_TIMEOUT(worker.frame().simulationTime >= secondsToNanoseconds(125.0) &&
                                     worker.state() != SimulatorState::Executing,
                                 120000);
        QTest::qWait(1500);  // the last reading and point
        // The panel alone, as wide as a maximized window's bottom dock.
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("SchedulerDock"));
        dock->setFloating(true);
        dock->resize(1500, 560);
        QTest::qWait(1500);
        QVERIFY(dock->grab().save(file));
    }

  private:
    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
    SchedulerPanel* panel_ = nullptr;
};

QTEST_MAIN(SchedulerPanelTest)
#include "test_gui_scheduler.moc"
