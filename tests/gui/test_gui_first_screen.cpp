// The baseline's first screen (issue 14; scenarios/baseline/workbench.ini, docs/views.md): the
// window fills the screen, the attitude view large with the orbit view beside it, both rendered
// by Qt 3D (Mesa under Xvfb), a Vector3D forcing the Sun, a Knob forcing the arrays' command and
// a TorquePad on the perturbation torque, plots of the CSS currents and of the Sun-determination
// error, the event log docked. Runs on xcb under its own xvfb-run (1920 x 1080): the offscreen
// platform has no OpenGL.
// With LEME_STALL_3D=1 it is also the stall benchmark with all of it open and fed: a 10 ms GUI
// timer's worst lateness over an AFAP run, printed and checked against 50 ms, with the slowest
// GUI events listed, and the frames each view showed meanwhile (they must keep coming: a view
// that stopped drawing would make the figure meaningless). Not in CI, as a timing figure is a
// benchmark's: the views draw on render threads of their own (scene_render_thread.h), and on
// this GPU-less machine, with nothing else running, the worst lateness is 15-38 ms
// (docs/views.md, issue 14).

#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QScreen>
#include <QSignalSpy>
#include <QTimer>
#include <cstdio>
#include <memory>
#include <set>
#include <vector>

#include "app/gui/binding/binding_manager.h"
#include "app/gui/plots/plot_docks.h"
#include "app/gui/plots/plot_panel.h"
#include "app/gui/plots/plots_feature.h"
#include "app/gui/views3d/view_3d_holder.h"
#include "gui_test_support.h"
#include "tests/sanitizer_build.h"
#include "views/3d/opengl_renderer.h"
#include "views/3d/scene_3d_widget.h"

using namespace leme;
using namespace leme::gui;

namespace {

// A rendered scene has shading and lines; a view that never drew is one flat colour.
int distinctColours(const QImage& image) {
    std::set<QRgb> colours;
    for (int y = 0; y < image.height(); y += 4) {
        for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
    }
    return int(colours.size());
}

}  // namespace

class FirstScreenTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // the 3D docks use Mesa (gui_test_support.h)
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("baseline")));
        QTest::qWait(500);
    }

    void cleanupTestCase() { window_.reset(); }

    void theWindowFillsTheScreen() {
        const QRect screen = window_->screen()->availableGeometry();
        QVERIFY2(window_->width() >= screen.width() * 95 / 100,
                 qPrintable(QStringLiteral("%1 of %2").arg(window_->width()).arg(screen.width())));
        QVERIFY(window_->height() >= screen.height() * 90 / 100);
    }

    void theDocksAreOpen() {
        for (const char* name : {"AttitudeDock", "OrbitDock", "BindingDock1", "BindingDock2",
                                 "BindingDock3", "PlotsDock", "PlotsDock2", "EventLogDock"}) {
            auto* dock = window_->findChild<QDockWidget*>(QLatin1String(name));
            QVERIFY2(dock, name);
            QVERIFY2(dock->isVisible() && !dock->isFloating(), name);
            QVERIFY2(dock->width() > 100 && dock->height() > 100, name);
        }
        // The attitude view is the large one, the orbit view beside it (not below).
        auto* attitude = window_->findChild<QDockWidget*>(QStringLiteral("AttitudeDock"));
        auto* orbit = window_->findChild<QDockWidget*>(QStringLiteral("OrbitDock"));
        QVERIFY(attitude->width() > orbit->width());
        QVERIFY(orbit->x() >= attitude->x() + attitude->width() - 10);
        QVERIFY(attitude->width() > window_->width() / 4);
    }

    void theWidgetsAreBoundToSteer() {
        const auto& bindings = window_->bindings()->bindings();
        QCOMPARE(int(bindings.size()), 3);
        QCOMPARE(bindings[0]->spec().widgetType, QStringLiteral("Vector3D"));
        QCOMPARE(bindings[0]->spec().fieldPath, QStringLiteral("Sun.Sun_Y_Direction_J"));
        QVERIFY(bindings[0]->spec().force);
        QCOMPARE(bindings[1]->spec().widgetType, QStringLiteral("Knob"));
        QCOMPARE(bindings[1]->spec().fieldPath,
                 QStringLiteral("BaptaController.Bapta_Y_CommandedAngle"));
        QVERIFY(bindings[1]->spec().force);
        QCOMPARE(bindings[2]->spec().widgetType, QStringLiteral("TorquePad"));
        QCOMPARE(bindings[2]->spec().fieldPath,
                 QStringLiteral("SCDynamics.SCDyn_U_PerturbationTorque_B"));
    }

    void thePlotsShowTheSensorsAndTheError() {
        const auto& plots = window_->feature<plots::PlotsFeature>()->docks()->plots();
        QCOMPARE(int(plots.size()), 2);
        QCOMPARE(plots[0]->fieldPaths().size(), 1);
        QCOMPARE(plots[0]->fieldPaths().front(), QStringLiteral("CSSAsbShadow.CSS_Y_Currents"));
        QCOMPARE(plots[1]->fieldPaths().front(), QStringLiteral("Monitor.Mon_Y_SunDetError"));
    }

    void bothViewsRender() {
        const auto holders = window_->findChildren<views3d::View3DHolder*>();
        QCOMPARE(int(holders.size()), 2);
        for (views3d::View3DHolder* holder : holders) {
            QVERIFY(holder->isVisible());
            QSignalSpy captured(holder, &views3d::View3DHolder::frameCaptured);
            // A few frames: the first may come before the meshes and textures.
            for (int i = 0; i < 3; ++i) {
                holder->captureNow();
                QVERIFY(captured.wait(30000));
            }
            QVERIFY(!holder->lastFrame().isNull());
            QVERIFY2(
                distinctColours(holder->lastFrame()) > 50,
                qPrintable(QStringLiteral("%1 colours").arg(distinctColours(holder->lastFrame()))));
        }
        const QString folder = qEnvironmentVariable("LEME_VIEW_SCREENSHOTS", QDir::tempPath());
        window_->grab().save(QDir(folder).filePath(QStringLiteral("first-screen.png")));
    }

    // The stall benchmark with the first screen open: both views fed, in turn, while
    // the baseline runs as fast as it can (LEME_STALL_3D=1).
    void anAfapRunKeepsTheEventLoopResponsive() {
        if (!qEnvironmentVariableIsSet("LEME_STALL_3D"))
            QSKIP("the 3D stall benchmark: LEME_STALL_3D=1");
        const auto views = window_->findChildren<views::Scene3DWidget*>();
        std::vector<std::unique_ptr<QSignalSpy>> frames;
        for (auto* view : views)
            frames.push_back(std::make_unique<QSignalSpy>(view, &views::Scene3DWidget::frameShown));
        QCOMPARE(frames.size(), std::size_t{2});
        window_->worker()->setSpeed(Speed{});
        window_->worker()->run();
        static_cast<testing::TimedApplication*>(QCoreApplication::instance())->forgetSlowest();
        const testing::StallMeasurement stalls = testing::measureStalls(15000);
        const qint64 elapsedMs = stalls.elapsedMs;
        const Nanoseconds simulated = window_->worker()->frame().simulationTime;
        window_->worker()->hold();
        std::printf(
            "GUI stall with the first screen (3D views open, drawn at %.2f of their size): worst "
            "timer lateness %lld ms of the workbench's own (%lld ms on the wall clock) over "
            "%.1f s wall (AFAP), %s s simulated\n",
            views::renderScale(), static_cast<long long>(stalls.worstOwnMs),
            static_cast<long long>(stalls.worstMs), double(elapsedMs) / 1000.0,
            formatSeconds(simulated).c_str());
        for (std::size_t i = 0; i < frames.size(); ++i)
            std::printf("frames %s showed meanwhile: %lld\n", views[i]->metaObject()->className(),
                        static_cast<long long>(frames[i]->count()));
        std::fflush(stdout);
        QVERIFY(simulated > 0);
        // The views were fed ten times a second: each showed a frame at least every second.
        for (const auto& shown : frames) QVERIFY(shown->count() >= elapsedMs / 1000);
        // The 50 ms goal is the ordinary build's; a sanitizer's slowdown is not the GUI stalling.
        if (leme::kSanitizerBuild) {
            qInfo("sanitizer build: the 50 ms lateness goal is not asserted (sanitizer_build.h)");
            return;
        }
        QVERIFY2(stalls.worstOwnMs < 50,
                 qPrintable(QStringLiteral("worst lateness %1 ms").arg(stalls.worstOwnMs)));
    }

  private:
    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

LEME_TIMED_TEST_MAIN(FirstScreenTest)
#include "test_gui_first_screen.moc"
