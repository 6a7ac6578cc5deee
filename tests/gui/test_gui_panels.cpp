// The workbench's extra docks on the baseline scenario: the Qt 3D attitude and orbit docks follow
// the frames; a breakpoint added in the dialog holds the run and is highlighted; a plot gets
// points while running and exports them; the scheduler panel lists the tasks with their period.
// The 3D docks render through Qt 3D, so this test runs on xcb (under xvfb-run in CI).

#include <QDockWidget>
#include <QFile>
#include <QGuiApplication>
#include <QScreen>
#include <QTableWidget>

#include "app/gui/panels/breakpoints_dialog.h"
#include "app/gui/panels/plot_panel.h"
#include "app/gui/panels/scheduler_panel.h"
#include "app/gui/panels/views_3d_feeder.h"
#include "app/gui/panels/workbench_panels.h"
#include "gui_test_support.h"
#include "views/3d/attitude_view.h"
#include "views/3d/orbit_view.h"

using namespace leme;
using namespace leme::gui;
using namespace leme::gui::panels;

namespace {
constexpr Nanoseconds kSecond = 1'000'000'000;
}

class PanelsTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        window_ = std::make_unique<MainWindow>();
        window_->resize(1400, 900);
        window_->show();
        // The 3D docks start closed (software GL costs an AFAP run its CPU); open them here.
        for (const char* name : {"AttitudeDock", "OrbitDock"}) {
            if (auto* dock = window_->findChild<QDockWidget*>(QLatin1String(name))) dock->show();
        }
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline"), 120000));
        QVERIFY(window_->panels());
        // A missing OpenGL fails, never skips.
        QVERIFY2(window_->panels()->attitudeView() && window_->panels()->orbitView(),
                 "no OpenGL: the 3D docks show a notice");
    }

    void cleanupTestCase() { window_.reset(); }

    void docksAreThere() {
        for (const char* name : {"AttitudeDock", "OrbitDock", "PlotsDock", "SchedulerDock"}) {
            auto* dock = window_->findChild<QDockWidget*>(QLatin1String(name));
            QVERIFY2(dock, name);
        }
        QVERIFY(window_->panels()->breakpointsAction());
    }

    void attitudeDockFollowsTheFrames() {
        SimulationWorker* worker = window_->worker();
        const Nanoseconds start = worker->frame().simulationTime;
        worker->runUntil(start + 2 * kSecond);
        QTRY_VERIFY_WITH_TIMEOUT(worker->state() != SimulatorState::Executing &&
                                     worker->frame().simulationTime >= start + 2 * kSecond,
                                 60000);
        // The last frame is the held state; the view shows exactly its quaternion once the
        // feeder's trailing feed (up to kFeedIntervalMs after the last frame) has run.
        const views::FrameLayout& layout = worker->layout();
        std::optional<std::size_t> q;
        for (std::size_t i = 0; i < layout.fieldCount(); ++i) {
            if (layout.field(i).path() == "SCDynamics.SCDyn_Y_Attitude_J") q = i;
        }
        QVERIFY(q);
        const views::SimulationFrame& frame = worker->frame();
        const QQuaternion expected(float(layout.elementAsDouble(frame, *q, 3)),
                                   float(layout.elementAsDouble(frame, *q, 0)),
                                   float(layout.elementAsDouble(frame, *q, 1)),
                                   float(layout.elementAsDouble(frame, *q, 2)));
        auto matches = [&] {
            const QQuaternion shown = window_->panels()->attitudeView()->attitude();
            return qFuzzyCompare(shown.normalized().toVector4D(),
                                 expected.normalized().toVector4D()) ||
                   qFuzzyCompare(shown.normalized().toVector4D(),
                                 -expected.normalized().toVector4D());
        };
        QTRY_VERIFY_WITH_TIMEOUT(matches(), 5000);
        // The orbit dock accumulated a trail and placed the spacecraft in Earth radii.
        QVERIFY(window_->panels()->feeder()->trailSize() > 1);
        const float r = window_->panels()->orbitView()->spacecraftScenePosition().length();
        QVERIFY2(r > 1.0f && r < 10.0f, qPrintable(QString::number(r)));
    }

    void docksRenderTheScenes() {
        // Each dock draws its scene (not a blank frame); the whole screen is kept for a look.
        for (views::Scene3DWidget* view :
             {static_cast<views::Scene3DWidget*>(window_->panels()->attitudeView()),
              static_cast<views::Scene3DWidget*>(window_->panels()->orbitView())}) {
            const QImage frame = view->captureFrame();
            QVERIFY(!frame.isNull());
            const QRgb background = frame.pixel(0, 0);
            int different = 0;
            for (int y = 0; y < frame.height(); y += 4) {
                for (int x = 0; x < frame.width(); x += 4) {
                    if (frame.pixel(x, y) != background) ++different;
                }
            }
            QVERIFY2(different > 50, qPrintable(QString::number(different)));
        }
        const QString dir = qEnvironmentVariable("LEME_VIEW_SCREENSHOTS", QDir::tempPath());
        QGuiApplication::primaryScreen()->grabWindow(0).save(
            QDir(dir).filePath(QStringLiteral("gui-panels-screen.png")));
    }

    void breakpointHoldsAndIsHighlighted() {
        BreakpointsDialog* dialog = window_->panels()->breakpoints();
        window_->panels()->breakpointsAction()->trigger();
        QVERIFY(dialog->isVisible());
        dialog->addBreakpoint(QStringLiteral("moving"),
                              QStringLiteral("SCDynamics.SCDyn_Y_Position_J[0] changes"), false);
        QTRY_VERIFY(dialog->rowOf(QStringLiteral("moving")) >= 0);
        // A refused rule leaves the table as it was.
        dialog->addBreakpoint(QStringLiteral("bad"), QStringLiteral("No.Such_Field > 1"), false);
        QTest::qWait(200);
        QCOMPARE(dialog->rowOf(QStringLiteral("bad")), -1);

        SimulationWorker* worker = window_->worker();
        const Nanoseconds before = worker->frame().simulationTime;
        worker->run();
        QTRY_VERIFY_WITH_TIMEOUT(!window_->lastBreakpoint().isEmpty(), 20000);
        QTRY_VERIFY(worker->state() != SimulatorState::Executing);
        QVERIFY(window_->lastBreakpoint().startsWith(QStringLiteral("moving")));
        QTRY_COMPARE(dialog->highlighted(), QStringLiteral("moving"));
        const int row = dialog->rowOf(QStringLiteral("moving"));
        QVERIFY(row >= 0);
        QCOMPARE(dialog->table()->item(row, 0)->background().color(), QColor(255, 200, 120));
        // Held within a few instants of the start.
        QTest::qWait(300);
        QVERIFY(worker->frame().simulationTime - before < 2 * kSecond);

        // Disabled, the run goes on; removed, it is gone.
        dialog->setBreakpointEnabled(QStringLiteral("moving"), false);
        QTRY_COMPARE(
            dialog->table()->item(dialog->rowOf(QStringLiteral("moving")), 3)->checkState(),
            Qt::Unchecked);
        dialog->removeBreakpoint(QStringLiteral("moving"));
        QTRY_COMPARE(dialog->rowOf(QStringLiteral("moving")), -1);
        dialog->hide();
    }

    void plotGetsPointsWhileRunning() {
        PlotPanel* plots = window_->panels()->plots();
        QVERIFY(!plots->addField(QStringLiteral("No.Such_Field")));
        QVERIFY(plots->addField(QStringLiteral("SCDynamics.SCDyn_Y_Position_J")));
        QVERIFY(plots->addField(QStringLiteral("SAG1.SAG_Y_Angle")));
        QCOMPARE(plots->seriesCount(), 4);
        SimulationWorker* worker = window_->worker();
        worker->setSpeed(Speed{});
        worker->run();
        QTRY_VERIFY_WITH_TIMEOUT(plots->pointCount() > 4 * 5, 20000);
        plots->setPaused(true);
        QTest::qWait(100);
        const int paused = plots->pointCount();
        QTest::qWait(300);
        QCOMPARE(plots->pointCount(), paused);
        worker->hold();
        QTRY_VERIFY(worker->state() != SimulatorState::Executing);

        const QString csv = QDir(settingsDir_.path()).filePath(QStringLiteral("plot.csv"));
        QVERIFY(plots->exportCsv(csv));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = file.readAll().split('\n');
        QVERIFY(lines.front().startsWith("time_s,SCDynamics.SCDyn_Y_Position_J[0]"));
        QVERIFY(lines.size() > 5);
        const QString png = QDir(settingsDir_.path()).filePath(QStringLiteral("plot.png"));
        QVERIFY(plots->exportPng(png));
        QVERIFY(QFile(png).size() > 0);
        plots->setPaused(false);
    }

    void schedulerListsTheTasks() {
        SchedulerPanel* scheduler = window_->panels()->scheduler();
        QSignalSpy refreshed(scheduler, &SchedulerPanel::refreshed);
        scheduler->refresh();
        QVERIFY(refreshed.wait(5000));
        QTableWidget* table = scheduler->table();
        QVERIFY(table->rowCount() > 0);
        int atTenHertz = 0;
        for (int i = 0; i < table->rowCount(); ++i) {
            if (table->item(i, 2)->text() == QStringLiteral("0.1 s")) ++atTenHertz;
        }
        QVERIFY2(atTenHertz > 0, qPrintable(table->item(0, 2)->text()));
    }

    void scenarioWithoutTheFieldsKeepsTheDefaultScene() {
        MainWindow other;
        other.show();
        QVERIFY(testing::openAndWait(other, testing::scenarioPath("testing")));
        other.worker()->runUntil(kSecond);
        QTRY_VERIFY_WITH_TIMEOUT(other.worker()->frame().simulationTime >= kSecond, 20000);
        QCOMPARE(other.panels()->attitudeView()->attitude(), QQuaternion());
        QCOMPARE(other.panels()->feeder()->trailSize(), 0);
    }

  private:
    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(PanelsTest)
#include "test_gui_panels.moc"
