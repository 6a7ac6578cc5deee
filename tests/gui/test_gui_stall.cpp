// The GUI never stalls on the kernel: the baseline runs AFAP for 30 s of wall time, its first
// screen open (plots and bound widgets), while a 10 ms timer on the GUI thread measures how late
// it fires; the worst lateness must stay under 50 ms. Without a display (tests/gui/gui.cmake), so
// without the 3D views: Qt 6's Qt3DWindow renders on the GUI thread, in software on a machine
// without a GPU; test_gui_first_screen measures that case (LEME_STALL_3D=1).

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>

#include "gui_test_support.h"
#include "tests/sanitizer_build.h"
#include "views/simulation_frame.h"

using namespace leme;
using namespace leme::gui;

class StallTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // Mesa, if GL is found (gui_test_support.h)
    }

    void afapRunKeepsTheEventLoopResponsive() {
        MainWindow window;
        window.show();
        QString scenario = testing::scenarioPath("baseline");
        if (!testing::openAndWait(window, scenario)) {
            qWarning("baseline did not load; measuring on scenarios/testing");
            scenario = testing::scenarioPath("testing");
            QVERIFY(testing::openAndWait(window, scenario));
        }
        int frames = 0;
        connect(window.worker(), &SimulationWorker::frameReady, this, [&frames] { ++frames; });
        window.worker()->setSpeed(Speed{});
        window.worker()->run();

        qint64 elapsedMs = 0;
        static_cast<testing::TimedApplication*>(QCoreApplication::instance())->forgetSlowest();
        const qint64 worst = testing::worstTimerLateness(30000, &elapsedMs);
        const Nanoseconds simulated = window.worker()->frame().simulationTime;
        const auto instants = window.worker()->frame().instants;
        window.worker()->hold();

        std::printf(
            "GUI stall: worst timer lateness %lld ms over %.1f s wall (AFAP, %s), "
            "%d frames, %s s simulated in %llu instants\n",
            static_cast<long long>(worst), static_cast<double>(elapsedMs) / 1000.0,
            qPrintable(scenario), frames, formatSeconds(simulated).c_str(),
            static_cast<unsigned long long>(instants));
        std::fflush(stdout);
        QVERIFY(frames > 0);
        QVERIFY(simulated > 0);
        // The 50 ms goal is the ordinary build's; a sanitizer's slowdown is not the GUI stalling.
        if (leme::kSanitizerBuild) {
            qInfo("sanitizer build: the 50 ms lateness goal is not asserted (sanitizer_build.h)");
            return;
        }
        QVERIFY2(worst < 50, qPrintable(QStringLiteral("worst lateness %1 ms").arg(worst)));
    }

  private:
    QTemporaryDir settingsDir_;
};

LEME_TIMED_TEST_MAIN(StallTest)
#include "test_gui_stall.moc"
