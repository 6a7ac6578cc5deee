// The GUI never stalls on the kernel: the baseline runs AFAP for 30 s of wall time, its first
// screen open (plots and bound widgets), while a 10 ms timer on the GUI thread measures how late
// it fires. The worst lateness must stay under 50 ms, leaving out the time the machine kept the
// GUI thread waiting for a CPU this process was not using (testing::StallMeasurement). Without a
// display (tests/gui/gui.cmake), so without the 3D views: test_gui_first_screen measures the
// first screen with them.

#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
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

    void theMeasurementSeesAStallOfTheGuiThread() {
        // The measurement's own check: 80 ms of work in one event, then 80 ms asleep inside
        // another (a wait on a lock, say), are each the workbench's lateness.
        QTimer::singleShot(300, [] {
            QElapsedTimer busy;
            busy.start();
            volatile double sink = 0.0;
            while (busy.elapsed() < 80) sink = sink + 1.0;
        });
        const testing::StallMeasurement working = testing::measureStalls(900);
        QTimer::singleShot(300, [] { QThread::msleep(80); });
        const testing::StallMeasurement waiting = testing::measureStalls(900);
        std::printf("a stall of 80 ms: %lld ms of the workbench's own working, %lld waiting\n",
                    static_cast<long long>(working.worstOwnMs),
                    static_cast<long long>(waiting.worstOwnMs));
        // Over the 50 ms goal, as afapRunKeepsTheEventLoopResponsive would find them.
        QVERIFY(working.worstOwnMs >= 50);
        QVERIFY(waiting.worstOwnMs >= 50);
        QVERIFY(working.worstMs >= working.worstOwnMs);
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

        static_cast<testing::TimedApplication*>(QCoreApplication::instance())->forgetSlowest();
        const testing::StallMeasurement stalls = testing::measureStalls(30000);
        const Nanoseconds simulated = window.worker()->frame().simulationTime;
        const auto instants = window.worker()->frame().instants;
        window.worker()->hold();

        std::printf(
            "GUI stall: worst timer lateness %lld ms of the workbench's own (%lld ms on the wall "
            "clock, with the machine's waits%s) over %.1f s wall (AFAP, %s), %d frames, %s s "
            "simulated in %llu instants\n",
            static_cast<long long>(stalls.worstOwnMs), static_cast<long long>(stalls.worstMs),
            stalls.waitsKnown ? "" : ", not known here",
            static_cast<double>(stalls.elapsedMs) / 1000.0, qPrintable(scenario), frames,
            formatSeconds(simulated).c_str(), static_cast<unsigned long long>(instants));
        std::fflush(stdout);
        QVERIFY(frames > 0);
        QVERIFY(simulated > 0);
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
};

LEME_TIMED_TEST_MAIN(StallTest)
#include "test_gui_stall.moc"
