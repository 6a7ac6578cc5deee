// The GUI never stalls on the kernel: the baseline runs AFAP for 30 s of wall time, its first
// screen open (plots and bound widgets), while a 10 ms timer on the GUI thread measures how late
// it fires; the worst lateness must stay under 50 ms. Without a display (tests/gui/gui.cmake), so
// without the 3D views: Qt 6's Qt3DWindow renders on the GUI thread, in software on a machine
// without a GPU; test_gui_first_screen measures that case (LEME_STALL_3D=1).

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <cstdio>
#include <map>
#include <string>

#include "gui_test_support.h"
#include "views/simulation_frame.h"

using namespace leme;
using namespace leme::gui;

class StallTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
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
        QVERIFY2(worst < 50, qPrintable(QStringLiteral("worst lateness %1 ms").arg(worst)));
    }

  private:
    QTemporaryDir settingsDir_;
};

// Times every event the GUI thread dispatches, so a failing run says what was slow.
class TimedApplication : public QApplication {
  public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override {
        // Taken before: the receiver may be gone after (a deferred delete).
        const QMetaObject* meta = receiver->metaObject();
        const QMetaObject* parentMeta =
            receiver->parent() ? receiver->parent()->metaObject() : nullptr;
        const int type = event->type();
        QElapsedTimer clock;
        clock.start();
        const bool result = QApplication::notify(receiver, event);
        const qint64 ms = clock.elapsed();
        if (ms >= kSlowMs) {
            std::string key = std::string(meta->className());
            if (parentMeta) key += std::string(" in ") + parentMeta->className();
            key += " event " + std::to_string(type);
            Slow& slow = slowest[key];
            slow.worstMs = std::max(slow.worstMs, ms);
            ++slow.count;
        }
        return result;
    }

    static constexpr qint64 kSlowMs = 8;
    struct Slow {
        qint64 worstMs = 0;
        int count = 0;
    };
    std::map<std::string, Slow> slowest;
};

int main(int argc, char** argv) {
    TimedApplication app(argc, argv);
    StallTest test;
    const int failures = QTest::qExec(&test, argc, argv);
    for (const auto& [key, slow] : app.slowest)
        std::printf("slow GUI event: %s, worst %lld ms, %d times >= %lld ms\n", key.c_str(),
                    static_cast<long long>(slow.worstMs), slow.count,
                    static_cast<long long>(TimedApplication::kSlowMs));
    return failures;
}
#include "test_gui_stall.moc"
