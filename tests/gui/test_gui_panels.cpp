// The workbench's extra docks on the baseline scenario: the Qt 3D attitude and orbit docks follow
// the frames; a breakpoint added in the dialog holds the run and is highlighted; a plot gets
// points while running and exports them; the scheduler panel lists the tasks with their period.
// The 3D docks render through Qt 3D, so this test runs on xcb (under xvfb-run in CI).

#include <QChart>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QGuiApplication>
#include <QScreen>
#include <QSignalSpy>
#include <QTableWidget>
#include <QThread>
#include <QUndoStack>
#include <QValueAxis>
#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include "app/gui/breakpoints/breakpoints_dialog.h"
#include "app/gui/breakpoints/breakpoints_feature.h"
#include "app/gui/plots/plot_chart_view.h"
#include "app/gui/plots/plot_docks.h"
#include "app/gui/plots/plot_panel.h"
#include "app/gui/plots/plots_feature.h"
#include "app/gui/scheduler/scheduler_feature.h"
#include "app/gui/scheduler/scheduler_panel.h"
#include "app/gui/thermal/thermal_feature.h"
#include "app/gui/thermal/thermal_panel.h"
#include "app/gui/views3d/albedo_layer_source.h"
#include "app/gui/views3d/view_inputs_panel.h"
#include "app/gui/views3d/views3d_feature.h"
#include "app/gui/views3d/views_3d_feeder.h"
#include "gui_test_support.h"
#include "kernel/literal.h"
#include "views/3d/attitude_view.h"
#include "views/3d/orbit_view.h"

using namespace leme;
using namespace leme::gui;
using namespace leme::gui::views3d;
using namespace leme::gui::plots;

namespace {
constexpr Nanoseconds kSecond = 1'000'000'000;
}

class PanelsTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // the 3D docks use Mesa (gui_test_support.h)
        window_ = std::make_unique<MainWindow>();
        window_->resize(1400, 900);
        window_->show();
        // The 3D docks start closed (software GL costs an AFAP run its CPU); open them here.
        for (const char* name : {"AttitudeDock", "OrbitDock"}) {
            if (auto* dock = window_->findChild<QDockWidget*>(QLatin1String(name))) dock->show();
        }
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline"), 120000));
        QVERIFY(window_->feature<plots::PlotsFeature>());
        // A missing OpenGL fails, never skips.
        QVERIFY2(window_->feature<views3d::Views3DFeature>()->attitudeView() &&
                     window_->feature<views3d::Views3DFeature>()->orbitView(),
                 "no OpenGL: the 3D docks show a notice");
    }

    void cleanupTestCase() { window_.reset(); }

    void docksAreThere() {
        for (const char* name : {"AttitudeDock", "OrbitDock", "PlotsDock", "SchedulerDock"}) {
            auto* dock = window_->findChild<QDockWidget*>(QLatin1String(name));
            QVERIFY2(dock, name);
        }
        QVERIFY(window_->feature<breakpoints::BreakpointsFeature>()->showAction());
    }

    void attitudeDockFollowsTheFrames() {
        SimulationWorker* worker = window_->worker();
        const Nanoseconds start = worker->frame().simulationTime;
        // Two held stops more than the feeder's 100 ms apart: at AFAP a 2 s run can take less
        // than a millisecond, so one stop could reach the 3D docks as a single frame.
        for (int leg = 1; leg <= 2; ++leg) {
            worker->runUntil(start + leg * kSecond);
            QTRY_VERIFY_WITH_TIMEOUT(worker->state() != SimulatorState::Executing &&
                                         worker->frame().simulationTime >= start + leg * kSecond,
                                     60000);
            QTest::qWait(250);
        }
        // The last frame is the held state; the view shows exactly its quaternion once the
        // feeder's trailing feed (at most 100 ms after it, later on a loaded machine) ran.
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
        const auto shows = [this, &expected] {
            const QVector4D shown = window_->feature<views3d::Views3DFeature>()
                                        ->attitudeView()
                                        ->attitude()
                                        .normalized()
                                        .toVector4D();
            const QVector4D wanted = expected.normalized().toVector4D();
            return qFuzzyCompare(shown, wanted) || qFuzzyCompare(shown, -wanted);
        };
        QTRY_VERIFY_WITH_TIMEOUT(shows(), 3000);
        // The orbit dock accumulated a trail and placed the spacecraft in Earth radii.
        QVERIFY(window_->feature<views3d::Views3DFeature>()->feeder()->trailSize() > 1);
        const float r = window_->feature<views3d::Views3DFeature>()
                            ->orbitView()
                            ->spacecraftScenePosition()
                            .length();
        QVERIFY2(r > 1.0f && r < 10.0f, qPrintable(QString::number(r)));
        // Both views have the held frame, so the feeding stops: a held run draws nothing.
        QTRY_VERIFY_WITH_TIMEOUT(!window_->feature<views3d::Views3DFeature>()->feeder()->feeding(),
                                 1000);
    }

    // The feeder never waits for a view drawing a frame (scene_render_thread.h): while another
    // thread holds the attitude view's scene, as its render thread does during a frame, a feed
    // returns at once and leaves that view for the retry, which feeds it once the frame ends.
    void aViewDrawingAFrameIsFedLaterNotWaitedFor() {
        auto* feature = window_->feature<views3d::Views3DFeature>();
        views::AttitudeView* attitude = feature->attitudeView();
        std::atomic<bool> held{false}, fedReturned{false}, waitedForTheFeed{false};
        std::thread frame([&] {
            const std::lock_guard scene(attitude->sceneMutex());
            held = true;
            QElapsedTimer clock;
            clock.start();
            while (!fedReturned && clock.elapsed() < 5000) QThread::msleep(1);
            waitedForTheFeed = !fedReturned;
        });
        while (!held) QThread::msleep(1);
        feature->feeder()->refresh();  // the newest frame again, to both views
        fedReturned = true;
        const bool behind = feature->feeder()->feeding();
        frame.join();
        QVERIFY(!waitedForTheFeed);
        QVERIFY(behind);
        QTRY_VERIFY_WITH_TIMEOUT(!feature->feeder()->feeding(), 2000);
    }

    void docksRenderTheScenes() {
        // Each dock draws its scene (not a blank frame); the whole screen is kept for a look.
        for (views::Scene3DWidget* view :
             {static_cast<views::Scene3DWidget*>(
                  window_->feature<views3d::Views3DFeature>()->attitudeView()),
              static_cast<views::Scene3DWidget*>(
                  window_->feature<views3d::Views3DFeature>()->orbitView())}) {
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

    void draggingAWingHandleSteersSag1() {
        // Fig 6.11: the edit mode's handle on SAG1's outer edge dragged 0.55 m out along the
        // wing, on a 0.25 m grid: SAG1's width goes 1.0 -> 1.5 m in the kernel, through the
        // steering path (journaled, undoable), and the CSS assembly takes it at the next step.
        SimulationWorker* worker = window_->worker();
        worker->hold();
        QTRY_VERIFY(worker->state() != SimulatorState::Executing);
        const double before = testing::kernelValue(*worker, "SAG1.SAG_P_Width").toDouble();
        QCOMPARE(before, 1.0);
        views::AttitudeView* view = window_->feature<views3d::Views3DFeature>()->attitudeView();
        view->setCameraMode(views::AttitudeView::CameraMode::Free);
        view->setEditMode(true);
        view->panelEditor()->setGridStep(0.25);
        QTest::qWait(300);
        using Dimension = views::PanelEditor::Dimension;
        const QVector3D handle = view->panelEditor()->handlePosition(0, Dimension::Width);
        const QVector3D along = 0.55f * view->panelEditor()->handleAxis(0, Dimension::Width);
        const QSize size = view->surfaceWidget()->size();
        const QPoint from = view->projectToFrame(view->bodyToWorld(handle), size).toPoint();
        const QPoint to = view->projectToFrame(view->bodyToWorld(handle + along), size).toPoint();
        QVERIFY2(QRect(QPoint(), size).contains(to), "the dragged handle is off the dock");
        auto* undo = window_->findChild<QUndoStack*>();
        QVERIFY(undo);
        const int commands = undo->count();
        QTest::mousePress(view->surfaceWidget(), Qt::LeftButton, {}, from);
        QVERIFY(view->panelEditor()->dragging());
        QTest::mouseMove(view->surfaceWidget(), to);
        QTest::mouseRelease(view->surfaceWidget(), Qt::LeftButton, {}, to);
        QTRY_COMPARE(testing::kernelValue(*worker, "SAG1.SAG_P_Width").toDouble(), 1.5);
        QTRY_COMPARE(undo->count(), commands + 1);
        // One step on, the wing's output and the CSS assembly's input follow.
        const Nanoseconds start = worker->frame().simulationTime;
        worker->runUntil(start + kSecond);
        QTRY_VERIFY_WITH_TIMEOUT(worker->state() != SimulatorState::Executing &&
                                     worker->frame().simulationTime >= start + kSecond,
                                 30000);
        QCOMPARE(testing::kernelValue(*worker, "CSSAsbShadow.CSS_U_SAG1Width").toDouble(), 1.5);
        QTRY_COMPARE(view->panel(0).width, 1.5);
        // Undone as any command: the width goes back.
        undo->undo();
        QTRY_COMPARE(testing::kernelValue(*worker, "SAG1.SAG_P_Width").toDouble(), 1.0);
        view->setEditMode(false);
    }

    void sensorMasksFollowTheFrames() {
        // Fig 6.8: the CSS fixed masks drawn on the sensors are the model's CSS_P_Mask* values.
        SimulationWorker* worker = window_->worker();
        worker->hold();
        QTRY_VERIFY(worker->state() != SimulatorState::Executing);
        const views::FrameLayout& layout = worker->layout();
        std::string box, enabled;
        for (std::size_t i = 0; i < layout.fieldCount(); ++i) {
            const std::string& path = layout.field(i).path();
            if (path.ends_with("CSS1.CSS_P_Mask1")) box = path;
            if (path.ends_with("CSS1.CSS_P_Mask1Enabled")) enabled = path;
        }
        QVERIFY(!box.empty() && !enabled.empty());
        int answers = 0;
        for (const auto& [target, value] : {std::pair{box, std::string("[-0.5,0.5,0.1,0.9]")},
                                            std::pair{enabled, std::string("true")}}) {
            SteeringCommand command;
            command.target = target;
            command.value = *parseLiteral(value);
            worker->send(command, [&answers](const Result& r) { answers += r.ok ? 1 : 100; });
        }
        QTRY_COMPARE(answers, 2);
        const Nanoseconds start = worker->frame().simulationTime;
        worker->runUntil(start + kSecond);
        QTRY_VERIFY_WITH_TIMEOUT(worker->state() != SimulatorState::Executing &&
                                     worker->frame().simulationTime >= start + kSecond,
                                 30000);
        const views::SunSensorEntity& css1 =
            window_->feature<views3d::Views3DFeature>()->attitudeView()->sensor(0);
        QTRY_VERIFY(css1.mask(0) && css1.mask(0)->enabled);
        QCOMPARE(css1.mask(0)->azimuthMin, -0.5);
        QCOMPARE(css1.mask(0)->elevationMax, 0.9);
    }

    void albedoLayersFollowTheModel() {
        // Figs 6.50, 6.51, 6.63: the cells the spacecraft sees, and those one sensor sees (a
        // subset: in front of its plane too), copied from the Albedo model; a new longitude
        // resolution rebuilds the layer (baseline 1 x 5 deg: 180 x 72 cells).
        views::OrbitView* orbit = window_->feature<views3d::Views3DFeature>()->orbitView();
        AlbedoLayerSource* source = window_->feature<views3d::Views3DFeature>()->albedoSource();
        QSignalSpy refreshed(source, &AlbedoLayerSource::refreshed);
        orbit->showAlbedoLayer(views::AlbedoLayerEntity::Layer::SeenBySpacecraft);
        QVERIFY2(refreshed.wait(10000), qPrintable(source->lastProblem()));
        views::AlbedoLayerEntity* layer = orbit->albedoLayer();
        QCOMPARE(layer->latitudeCount(), 180);
        QCOMPARE(layer->longitudeCount(), 72);
        int seen = 0, seenByCss1 = 0, css1Only = 0;
        for (quint16 flags : layer->visibility()) {
            const bool spacecraft = flags & views::AlbedoLayerEntity::kSeenBySpacecraft;
            const bool css1 = flags & (1u << 1);
            seen += spacecraft;
            seenByCss1 += css1;
            css1Only += css1 && !spacecraft;
        }
        // From 700 km the horizon is 25.4 deg away (acos(R/(R+h))): about 5 % of the sphere.
        const double fraction = double(seen) / layer->cellCount();
        QVERIFY2(fraction > 0.02 && fraction < 0.08, qPrintable(QString::number(fraction)));
        QVERIFY(seenByCss1 <= seen);
        QCOMPARE(css1Only, 0);
        const QString dir = qEnvironmentVariable("LEME_VIEW_SCREENSHOTS", QDir::tempPath());
        orbit->captureFrame();
        orbit->captureFrame().save(QDir(dir).filePath(QStringLiteral("view-orbit-seen.png")));

        SimulationWorker* worker = window_->worker();
        worker->hold();
        QTRY_VERIFY(worker->state() != SimulatorState::Executing);
        SteeringCommand coarser;
        coarser.target = "Albedo.Albedo_P_LonResolution";
        coarser.value = *parseLiteral("0.17453292519943295");  // 10 deg
        bool answered = false;
        worker->send(coarser, [&answered](const Result& r) { answered = r.ok; });
        QTRY_VERIFY(answered);
        const Nanoseconds start = worker->frame().simulationTime;
        worker->runUntil(start + kSecond);
        QTRY_VERIFY_WITH_TIMEOUT(worker->state() != SimulatorState::Executing &&
                                     worker->frame().simulationTime >= start + kSecond,
                                 30000);
        QTRY_COMPARE_WITH_TIMEOUT(layer->longitudeCount(), 36, 5000);
        QCOMPARE(layer->cellCount(), 180 * 36);
        coarser.value = *parseLiteral("0.087266462599716474");  // back to 5 deg
        answered = false;
        worker->send(coarser, [&answered](const Result& r) { answered = r.ok; });
        QTRY_VERIFY(answered);
        orbit->setAlbedoLayerVisible(false);
    }

    void breakpointHoldsAndIsHighlighted() {
        breakpoints::BreakpointsDialog* dialog =
            window_->feature<breakpoints::BreakpointsFeature>()->dialog();
        window_->feature<breakpoints::BreakpointsFeature>()->showAction()->trigger();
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
        // A plot of its own: the baseline's first screen has plots already.
        PlotPanel* plots = window_->feature<plots::PlotsFeature>()->docks()->addPlot();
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

    void aPlotOfEightElementsNamesThemShortly() {
        // The eight CSS currents: "[0]".."[7]" in the legend, the field as the chart's title
        // (eight full names do not fit a legend and come out elided to nothing); the CSV keeps
        // the full names.
        PlotPanel* plots = window_->feature<plots::PlotsFeature>()->docks()->addPlot();
        QVERIFY(plots->addField(QStringLiteral("CSSAsbShadow.CSS_Y_Currents")));
        QChart* chart = plots->chartView()->chart();
        QCOMPARE(chart->title(), QStringLiteral("CSSAsbShadow.CSS_Y_Currents"));
        QStringList names;
        for (const QAbstractSeries* series : chart->series()) names << series->name();
        QCOMPARE(names.size(), 8);
        QCOMPARE(names.front(), QStringLiteral("[0]"));
        QCOMPARE(names.back(), QStringLiteral("[7]"));
        // A scalar beside them keeps its name.
        QVERIFY(plots->addField(QStringLiteral("Monitor.Mon_Y_SunDetError")));
        QCOMPARE(chart->series().back()->name(), QStringLiteral("Monitor.Mon_Y_SunDetError"));
        const QString csv = QDir(settingsDir_.path()).filePath(QStringLiteral("currents.csv"));
        QVERIFY(plots->exportCsv(csv));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readLine().startsWith("time_s,CSSAsbShadow.CSS_Y_Currents[0],"));
    }

    void aPlotOfMillisecondsFillsItsAxis() {
        // The cycle time starts at 0 (no instant yet: the axis gets +-1) and then runs at about
        // a millisecond: the axis must shrink to it, not leave a flat line on the zero.
        SimulationWorker* worker = window_->worker();
        bool answered = false;
        worker->runTask(
            [](Simulator& sim) {
                Field* measure = sim.findField("Scheduler.Sched_P_Measure");
                return measure ? measure->set(*parseLiteral("true"))
                               : Result::failure("no Scheduler.Sched_P_Measure");
            },
            [&answered](const Result& r) {
                QVERIFY2(r.ok, r.message.c_str());
                answered = true;
            });
        QTRY_VERIFY(answered);
        PlotPanel* plots = window_->feature<plots::PlotsFeature>()->docks()->addPlot();
        QVERIFY(plots->addField(QStringLiteral("Scheduler.Sched_Y_CycleTime")));
        // Twenty simulated seconds of this run, measured: the field's past (earlier tests' runs,
        // unmeasured zeros) comes with it from the field history and fills the plot already.
        const Nanoseconds start = worker->frame().simulationTime;
        worker->setSpeed(Speed{});
        worker->run();
        QTRY_VERIFY_WITH_TIMEOUT(worker->frame().simulationTime > start + 20 * kSecond, 20000);
        worker->hold();
        QTRY_VERIFY(worker->state() != SimulatorState::Executing);
        QTest::qWait(2 * PlotPanel::kFlushMs);
        // The axis spans the plotted values (5 % either side), whatever they were on this
        // machine: the values as the plot exports them.
        const QString csv = QDir(settingsDir_.path()).filePath(QStringLiteral("cycle.csv"));
        QVERIFY(plots->exportCsv(csv));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        double low = 1e300, high = -1e300;
        for (const QByteArray& line : file.readAll().split('\n').mid(1)) {
            const QList<QByteArray> cells = line.split(',');
            if (cells.size() < 2) continue;
            low = std::min(low, cells[1].toDouble());
            high = std::max(high, cells[1].toDouble());
        }
        QVERIFY2(high > low && high < 0.5, qPrintable(QStringLiteral("%1 %2").arg(low).arg(high)));
        const QValueAxis* axis = plots->valueAxis();
        const double span = axis->max() - axis->min();
        QVERIFY2(span <= 1.5 * (high - low) && axis->min() <= low && axis->max() >= high,
                 qPrintable(QStringLiteral("axis %1..%2, data %3..%4")
                                .arg(axis->min())
                                .arg(axis->max())
                                .arg(low)
                                .arg(high)));
    }

    void schedulerListsTheTasks() {
        scheduler::SchedulerPanel* schedulerPanel =
            window_->feature<scheduler::SchedulerFeature>()->panel();
        QSignalSpy refreshed(schedulerPanel, &scheduler::SchedulerPanel::refreshed);
        schedulerPanel->refresh();
        QVERIFY(refreshed.wait(5000));
        QTableWidget* table = schedulerPanel->table();
        QVERIFY(table->rowCount() > 0);
        int atTenHertz = 0;
        for (int i = 0; i < table->rowCount(); ++i) {
            if (table->item(i, 2)->text() == QStringLiteral("0.1 s")) ++atTenHertz;
        }
        QVERIFY2(atTenHertz > 0, qPrintable(table->item(0, 2)->text()));
        // Tasks that have run show a processing time; the baseline's albedo task (a 12 960-cell
        // grid every 0.1 s) cannot take zero time, and its max is at least its mean.
        double longest = 0.0;
        for (int i = 0; i < table->rowCount(); ++i) {
            if (table->item(i, 6)->text().isEmpty()) continue;
            QVERIFY(table->item(i, 6)->text().toDouble() <= table->item(i, 7)->text().toDouble());
            longest = std::max(longest, table->item(i, 7)->text().toDouble());
        }
        QVERIFY(longest > 0.0);

        // Rescheduled from the panel (thesis 6.12), the task shows its new period.
        schedulerPanel->reschedule(QStringLiteral("Monitoring"), QStringLiteral("0.5"));
        auto periodOf = [table](const QString& task) {
            for (int i = 0; i < table->rowCount(); ++i) {
                if (table->item(i, 0)->text() == task) return table->item(i, 2)->text();
            }
            return QString();
        };
        QTRY_COMPARE_WITH_TIMEOUT(periodOf(QStringLiteral("Monitoring")), QStringLiteral("0.5 s"),
                                  5000);
    }

    void scenarioWithoutTheFieldsKeepsTheDefaultScene() {
        MainWindow other;
        other.show();
        QVERIFY(testing::openAndWait(other, testing::scenarioPath("testing")));
        other.worker()->runUntil(kSecond);
        QTRY_VERIFY_WITH_TIMEOUT(other.worker()->frame().simulationTime >= kSecond, 20000);
        QCOMPARE(other.feature<views3d::Views3DFeature>()->attitudeView()->attitude(),
                 QQuaternion());
        QCOMPARE(other.feature<views3d::Views3DFeature>()->feeder()->trailSize(), 0);
    }

    // Views follow the scenario, not the baseline's names: the baseline with its dynamics model
    // renamed shows its inputs unresolved with the reason, and its views once workbench.ini
    // names the fields under [views].
    void viewsFollowTheScenariosNames() {
        QTemporaryDir copy;
        QDir root(copy.path());
        QVERIFY(root.mkpath(QStringLiteral("body")) && root.mkpath(QStringLiteral("common")));
        auto renamed = [](const QString& from, const QString& to) {
            QFile in(from);
            QFile out(to);
            if (!in.open(QIODevice::ReadOnly) || !out.open(QIODevice::WriteOnly)) return false;
            // The instance, not its type: "model Body : SCDynamics", "Body.SCDyn_...".
            out.write(
                QString::fromUtf8(in.readAll())
                    .replace(QStringLiteral("model SCDynamics :"), QStringLiteral("model Body :"))
                    .replace(QStringLiteral("SCDynamics."), QStringLiteral("Body."))
                    .toUtf8());
            return true;
        };
        const QString scenarios = QStringLiteral(LEME_SOURCE_DIR "/scenarios/");
        QVERIFY(renamed(scenarios + QStringLiteral("baseline/scenario.leme"),
                        root.filePath(QStringLiteral("body/scenario.leme"))));
        for (const char* name : {"time.leme", "obsw.leme"}) {
            QVERIFY(renamed(scenarios + QStringLiteral("common/") + QLatin1String(name),
                            root.filePath(QStringLiteral("common/")) + QLatin1String(name)));
        }
        const QString scenario = root.filePath(QStringLiteral("body"));
        auto inputStatus = [](MainWindow& window, const QString& role) {
            QTableWidget* table = window.feature<views3d::Views3DFeature>()->viewInputs()->table();
            for (int i = 0; i < table->rowCount(); ++i) {
                if (table->item(i, 0)->text() == role) return table->item(i, 3)->text();
            }
            return QString();
        };
        {
            MainWindow window;
            window.show();
            QVERIFY(testing::openAndWait(window, scenario));
            QCOMPARE(inputStatus(window, QStringLiteral("attitude")),
                     QStringLiteral("no field SCDynamics.SCDyn_Y_Attitude_J"));
            QVERIFY(window.feature<views3d::Views3DFeature>()->viewInputs()->unresolved() >=
                    2);  // attitude, position
        }
        QFile ini(root.filePath(QStringLiteral("body/workbench.ini")));
        QVERIFY(ini.open(QIODevice::WriteOnly));
        ini.write("[views]\nattitude=Body.SCDyn_Y_Attitude_J\nposition=Body.SCDyn_Y_Position_J\n");
        ini.close();
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, scenario));
        QCOMPARE(inputStatus(window, QStringLiteral("attitude")), QStringLiteral("fed"));
        QCOMPARE(window.feature<views3d::Views3DFeature>()->viewInputs()->unresolved(), 0);
        window.worker()->runUntil(kSecond);
        QTRY_VERIFY_WITH_TIMEOUT(window.worker()->frame().simulationTime >= kSecond, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(
            window.feature<views3d::Views3DFeature>()->feeder()->trailSize() > 0, 5000);
    }

    // The thermal panel finds the scenario's networks by their fields (issue 15, Fig 6.56): the
    // bar's 500 nodes as a strip, the tank as one node; a click on the strip plots that node.
    void thermalPanelShowsTheNetworks() {
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, testing::scenarioPath("thermal")));
        thermal::ThermalPanel* panel = window.feature<thermal::ThermalFeature>()->panel();
        QVERIFY(panel->hasNetworks());
        QTRY_VERIFY(window.feature<thermal::ThermalFeature>()->dock()->isVisible());
        window.worker()->runUntil(secondsToNanoseconds(100));
        QTRY_VERIFY_WITH_TIMEOUT(
            window.worker()->frame().simulationTime >= secondsToNanoseconds(100), 20000);
        QTRY_VERIFY(!panel->networks().empty() && !panel->networks().front().kelvin.empty());
        std::map<QString, std::size_t> nodes;
        for (const auto& n : panel->networks()) nodes[n.path] = n.kelvin.size();
        QCOMPARE(nodes[QStringLiteral("Bar.Thermal_Y_Temperature")], std::size_t{500});
        QCOMPARE(nodes[QStringLiteral("Tank.Thermal_Y_Temperature")], std::size_t{1});
        QCOMPARE(panel->heaters().size(), std::size_t{1});
        // Kelvin everywhere: every node is a plausible temperature.
        for (const auto& n : panel->networks()) {
            for (double t : n.kelvin) QVERIFY2(t > 3.0 && t < 1000.0, qPrintable(n.path));
        }
        const QString node = panel->nodeAt(QPoint(panel->width() - 12, 30));
        QVERIFY2(node.startsWith(QStringLiteral("Bar.Thermal_Y_Temperature[")), qPrintable(node));
        QSignalSpy plotted(panel, &thermal::ThermalPanel::plotRequested);
        // Into the current plot, beside what the scenario's first screen plots there.
        PlotPanel* current = window.feature<plots::PlotsFeature>()->docks()->current();
        const int before = current->seriesCount();
        QTest::mouseClick(panel, Qt::LeftButton, {}, QPoint(panel->width() - 12, 30));
        QCOMPARE(plotted.count(), 1);
        QTRY_COMPARE(current->seriesCount(), before + 1);
    }

  private:
    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(PanelsTest)
#include "test_gui_panels.moc"
