// Sessions in the workbench (thesis 5.4.1, Figs 5.14, 5.15) on the testing scenario, whose spring
// has the closed form x(t) = cos(2t) (k = 4 N/m, m = 1 kg, x0 = 1 m, v0 = 0): record a run, play
// its node back and find the recorded values where the closed form puts them, step and jump,
// branch at a past time and change the spring there, see the child node in the tree and its
// composed history follow the root up to the branch and the new closed form after it; titles
// and notes are saved into the session folder; the session opens again from its folder; quitting
// with an unsaved note asks first.

#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>
#include <QTreeWidget>
#include <cmath>

#include "app/gui/breakpoints/breakpoints_feature.h"
#include "app/gui/history/history_panel.h"
#include "app/gui/history/session_controller.h"
#include "app/gui/plots/plot_docks.h"
#include "app/gui/plots/plot_panel.h"
#include "app/gui/plots/plots_feature.h"
#include "app/gui/scheduler/scheduler_feature.h"
#include "app/gui/thermal/thermal_feature.h"
#include "app/gui/views3d/views3d_feature.h"
#include "gui_test_support.h"

using namespace leme;
using namespace leme::gui;
using Mode = SessionController::Mode;

namespace {
constexpr double kSpringOmega = 2.0;  // sqrt(k / m) = sqrt(4 / 1)
Nanoseconds seconds(double s) { return secondsToNanoseconds(s); }

double kernelNumber(SimulationWorker& worker, const std::string& path) {
    return testing::kernelValue(worker, path).toDouble();
}

bool runTo(SimulationWorker& worker, double t) {
    worker.runUntil(seconds(t));
    return QTest::qWaitFor(
        [&] {
            return worker.frame().simulationTime >= seconds(t) &&
                   worker.state() != SimulatorState::Executing;
        },
        30000);
}
}  // namespace

class HistoryTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // Mesa, if GL is found (gui_test_support.h)
        sessionDir_ = QDir(work_.path()).filePath(QStringLiteral("session"));
    }

    void recordsPlaysBackAndBranches() {
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, testing::scenarioPath("testing")));
        SessionController* sessions = window.sessions();
        SimulationWorker& worker = *window.worker();

        sessions->record(sessionDir_, QStringLiteral("first run"));
        QTRY_COMPARE(sessions->mode(), Mode::Recording);
        QVERIFY(runTo(worker, 5.0));
        // A snapshot restored while recording would take the node back in time (its frames and
        // journal would no longer read back, as the soak found): refused, the action off.
        window.restoreSnapshot(QStringLiteral("/nonexistent.lsnap"));
        QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("records")));
        int restoreActions = 0;
        for (QAction* action : window.findChildren<QAction*>()) {
            if (action->text() != QStringLiteral("&Restore snapshot…")) continue;
            ++restoreActions;
            QVERIFY(!action->isEnabled());
        }
        QVERIFY(restoreActions > 0);

        // Playback of the root: the recorded values, where the closed form puts them. Opening
        // the node is work the user waits for: it is announced (a progress dialog after 1 s)
        // and its end too.
        QSignalSpy working(sessions, &SessionController::working);
        QSignalSpy done(sessions, &SessionController::workDone);
        sessions->select(QStringLiteral("0"));
        QCOMPARE(working.count(), 1);
        QTRY_COMPARE(sessions->mode(), Mode::Playback);
        QCOMPARE(done.count(), 1);
        QCOMPARE(sessions->firstTime(), 0);
        QCOMPARE(sessions->lastTime(), seconds(5.0));
        QVERIFY(!window.runHoldAction()->isEnabled());  // recorded values are not run from
        sessions->seek(seconds(2.0));
        QTRY_COMPARE(sessions->playbackTime(), seconds(2.0));
        QVERIFY(std::abs(kernelNumber(worker, "Spring.Osc_Y_Position") -
                         std::cos(kSpringOmega * 2.0)) < 1e-12);
        // The horizon slider shows 2 s of 0-5 s.
        HistoryPanel* panel = window.historyPanel();
        QTRY_COMPARE(panel->horizonSlider()->value(), 4000);
        sessions->stepFrame(+1);  // the frames are the 0.1 s instants
        QTRY_COMPARE(sessions->playbackTime(), seconds(2.1));
        // The slider jumps: 80 % of the span is 4 s.
        panel->horizonSlider()->setValue(8000);
        QTRY_COMPARE(sessions->playbackTime(), seconds(4.0));
        QVERIFY(std::abs(kernelNumber(worker, "Spring.Osc_Y_Position") -
                         std::cos(kSpringOmega * 4.0)) < 1e-12);

        // Branch at 2.1 s: the scenario reloads and is brought there exactly, then runs live.
        sessions->seek(seconds(2.1));
        QTRY_COMPARE(sessions->playbackTime(), seconds(2.1));
        QSignalSpy loaded(&window, &MainWindow::scenarioLoaded);
        panel->branchButton()->click();
        QVERIFY(loaded.wait(30000));
        QTRY_COMPARE(sessions->mode(), Mode::Recording);
        QCOMPARE(sessions->nodes().size(), std::size_t(2));
        const SessionNode& child = sessions->nodes().back();
        QCOMPARE(child.id, std::string("0.1"));
        QCOMPARE(child.parent, std::string("0"));
        QCOMPARE(child.start, seconds(2.1));
        QTRY_COMPARE(worker.frame().simulationTime, seconds(2.1));
        const double x0 = std::cos(kSpringOmega * 2.1);
        const double v0 = -kSpringOmega * std::sin(kSpringOmega * 2.1);
        QVERIFY(std::abs(kernelNumber(worker, "Spring.Osc_Y_Position") - x0) < 1e-12);
        QVERIFY(window.runHoldAction()->isEnabled());
        // The tree: the root with one child.
        QTreeWidget* tree = panel->tree();
        QTRY_COMPARE(tree->topLevelItemCount(), 1);
        QCOMPARE(tree->topLevelItem(0)->childCount(), 1);
        QCOMPARE(tree->topLevelItem(0)->child(0)->text(0), QStringLiteral("0.1"));

        // A softer spring in the branch: k = 1 N/m, so omega = 1 rad/s from 2.1 s on.
        bool answered = false;
        worker.send(
            SteeringCommand{SteeringAction::Set, "Spring.Osc_P_Stiffness", *parseLiteral("1.0")},
            [&answered](const Result& r) { answered = r.ok; });
        QTRY_VERIFY(answered);
        QVERIFY(runTo(worker, 4.0));

        // The child's composed history: the root's up to 2.1 s, its own after.
        sessions->select(QStringLiteral("0.1"));
        QTRY_COMPARE(sessions->mode(), Mode::Playback);
        QCOMPARE(sessions->currentNode(), QStringLiteral("0.1"));
        QCOMPARE(sessions->firstTime(), 0);
        QCOMPARE(sessions->lastTime(), seconds(4.0));
        sessions->seek(seconds(1.0));
        QTRY_COMPARE(sessions->playbackTime(), seconds(1.0));
        QVERIFY(std::abs(kernelNumber(worker, "Spring.Osc_Y_Position") -
                         std::cos(kSpringOmega * 1.0)) < 1e-12);
        sessions->seek(seconds(4.0));
        QTRY_COMPARE(sessions->playbackTime(), seconds(4.0));
        const double dt = 4.0 - 2.1;  // x(t) = x0 cos(w dt) + v0 / w sin(w dt), w = 1 rad/s
        QVERIFY(std::abs(kernelNumber(worker, "Spring.Osc_Y_Position") -
                         (x0 * std::cos(dt) + v0 * std::sin(dt))) < 1e-9);

        // Backward playback at 2x moves back in time.
        sessions->setFactor(-2.0);
        sessions->setPlaying(true);
        QTRY_VERIFY(sessions->playbackTime() < seconds(3.5));
        sessions->setPlaying(false);

        // Title and note of the child, into the session folder.
        panel->titleEdit()->setText(QStringLiteral("softer spring"));
        QMetaObject::invokeMethod(panel->titleEdit(), "editingFinished");
        QTRY_COMPARE(QString::fromStdString(sessions->nodes().back().title),
                     QStringLiteral("softer spring"));
        QTest::keyClicks(panel->noteEdit(), QStringLiteral("k = 1 N/m from 2.1 s"));
        QVERIFY(panel->hasUnsavedNote());
        panel->saveNote();
        QVERIFY(!panel->hasUnsavedNote());
        const QString noteFile = QDir(sessionDir_).filePath(QStringLiteral("nodes/0.1/note.txt"));
        QTRY_VERIFY(QFile::exists(noteFile));
        QFile note(noteFile);
        QVERIFY(note.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(note.readAll()), QStringLiteral("k = 1 N/m from 2.1 s"));
    }

    void opensARecordedSession() {
        MainWindow window;
        window.show();
        window.setReportErrorsToStderr(true);
        QSignalSpy opened(window.sessions(), &SessionController::opened);
        window.openPath(sessionDir_);
        QVERIFY(opened.wait(30000));
        QVERIFY2(opened.front().front().toBool(), qPrintable(opened.front().at(1).toString()));
        SessionController* sessions = window.sessions();
        QTRY_COMPARE(sessions->mode(), Mode::Playback);
        QCOMPARE(sessions->nodes().size(), std::size_t(2));
        QCOMPARE(QString::fromStdString(sessions->nodes().back().title),
                 QStringLiteral("softer spring"));
        QCOMPARE(sessions->note(QStringLiteral("0.1")), QStringLiteral("k = 1 N/m from 2.1 s"));
        QCOMPARE(sessions->lastTime(), seconds(5.0));  // the root is played first
        sessions->seek(seconds(3.0));
        QTRY_COMPARE(sessions->playbackTime(), seconds(3.0));
        QVERIFY(std::abs(kernelNumber(*window.worker(), "Spring.Osc_Y_Position") -
                         std::cos(kSpringOmega * 3.0)) < 1e-12);

        // Restoring a snapshot or replaying a journal would change a recorded node: both are
        // off during playback, like the run controls, and a direct call is refused with a word.
        const auto actionNamed = [&](const QString& text) {
            for (QAction* action : window.findChildren<QAction*>())
                if (action->text() == text) return action;
            return static_cast<QAction*>(nullptr);
        };
        QVERIFY(actionNamed(QStringLiteral("&Restore snapshot…")));
        QVERIFY(!actionNamed(QStringLiteral("&Restore snapshot…"))->isEnabled());
        QVERIFY(!actionNamed(QStringLiteral("Replay &journal…"))->isEnabled());
        window.restoreSnapshot(QStringLiteral("/nonexistent.lsnap"));
        QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("plays back")));
        QCOMPARE(sessions->mode(), Mode::Playback);
    }

    // Node ids repeat across sessions ("0" is every root): an unsaved note goes to its own
    // session when another opens, and the editor then shows the other session's note. Playback
    // leaves the plots (the live run) as they were.
    void aNoteStaysWithItsSessionAndPlotsKeepTheRun() {
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, testing::scenarioPath("testing")));
        SessionController* sessions = window.sessions();
        const QString second = QDir(work_.path()).filePath(QStringLiteral("second"));
        sessions->record(second, QStringLiteral("short run"));
        QTRY_COMPARE(sessions->mode(), Mode::Recording);
        QVERIFY(runTo(*window.worker(), 1.0));
        plots::PlotDocks* plots = window.feature<plots::PlotsFeature>()->docks();
        QVERIFY(plots->plotField(QStringLiteral("Spring.Osc_Y_Position")));
        const int points = plots->first()->pointCount();
        QVERIFY(points >= 11);  // 0 to 1 s every 0.1 s, from the field history
        sessions->select(QStringLiteral("0"));
        QTRY_COMPARE(sessions->mode(), Mode::Playback);
        sessions->seek(seconds(0.5));
        QTRY_COMPARE(sessions->playbackTime(), seconds(0.5));
        QTest::qWait(100);
        QCOMPARE(plots->first()->pointCount(), points);

        HistoryPanel* panel = window.historyPanel();
        QTest::keyClicks(panel->noteEdit(), QStringLiteral("about the short run"));
        QVERIFY(panel->hasUnsavedNote());
        QSignalSpy opened(sessions, &SessionController::opened);
        window.openPath(sessionDir_);
        QVERIFY(opened.wait(30000));
        QTRY_COMPARE(sessions->mode(), Mode::Playback);
        QCOMPARE(sessions->directory(), QDir(sessionDir_).absolutePath());
        QTRY_COMPARE(panel->noteEdit()->toPlainText(), QString());  // the first session's root
        QFile saved(QDir(second).filePath(QStringLiteral("nodes/0/note.txt")));
        QVERIFY(saved.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(saved.readAll()), QStringLiteral("about the short run"));
        QVERIFY(!QFile::exists(QDir(sessionDir_).filePath(QStringLiteral("nodes/0/note.txt"))));
    }

    void quittingWithAnUnsavedNoteAsks() {
        MainWindow window;
        window.show();
        window.setReportErrorsToStderr(true);
        QSignalSpy opened(window.sessions(), &SessionController::opened);
        window.openPath(sessionDir_);
        QVERIFY(opened.wait(30000));
        QTRY_COMPARE(window.sessions()->mode(), Mode::Playback);
        QTest::keyClicks(window.historyPanel()->noteEdit(), QStringLiteral("not yet saved"));
        QVERIFY(window.historyPanel()->hasUnsavedNote());
        bool asked = false;
        auto answer = [&asked](QMessageBox::StandardButton button) {
            QTimer::singleShot(200, [&asked, button] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                if (!box) return;
                asked = true;
                box->button(button)->click();
            });
        };
        answer(QMessageBox::Cancel);
        QVERIFY(!window.close());  // cancelled: the window stays
        QVERIFY(asked);
        QVERIFY(window.isVisible());
        asked = false;
        answer(QMessageBox::Discard);
        QVERIFY(window.close());
        QVERIFY(asked);
    }

  private:
    QTemporaryDir settingsDir_;
    QTemporaryDir work_;
    QString sessionDir_;
};

QTEST_MAIN(HistoryTest)
#include "test_gui_history.moc"
