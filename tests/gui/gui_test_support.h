#pragma once
// Helpers for the GUI tests: private settings, opening a scenario, reading the kernel's own view
// of a field on the simulation thread.

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/main_window.h"
#include "app/gui/simulation_worker.h"
#include "kernel/field.h"
#include "kernel/simulator.h"
#include "tests/event_counter.h"
#include "tests/gl_driver_pin.h"
#include "tests/machine_waits.h"

namespace leme::gui::testing {

// What the GUI thread did just before the worst lateness: TimedApplication keeps its recent
// events, the stall measurement copies those that ended inside its worst late window.
struct TracedEvent {
    qint64 endMs;
    qint64 durationMs;
    double cpuMs;  // the GUI thread's CPU time in it: far below durationMs, it was waiting
    std::string what;
};
inline QElapsedTimer& traceClock() {
    static QElapsedTimer clock = [] {
        QElapsedTimer started;
        started.start();
        return started;
    }();
    return clock;
}
inline std::deque<TracedEvent> recentEvents;
// The wall time the GUI thread has spent dispatching events (the outermost ones), in ms, as
// TimedApplication counts it; negative without one.
inline double guiBusyMs = -1.0;
inline std::vector<TracedEvent> worstWindow;

// What the stall measurement found. `worstMs` is the timer's worst lateness on the wall clock.
// `worstOwnMs` is the part of each lateness that is the workbench's: no more than the time the
// GUI thread spent handling events since the timer's last turn (TimedApplication counts it), and
// without the time the GUI thread, ready to run, waited for a CPU that this process was not using.
// The rest is the machine's. On the 2-vCPU VMs these tests run on, `perf sched timehist` showed
// a CPU left idle for 32 ms, then given to another program, while the GUI thread, woken by its
// timer, waited on it for 40 ms (a hypervisor's pause); and timer wake-ups 50 ms late while the
// GUI thread had nothing to do. Time the GUI thread spends waiting inside an event (on a lock the
// simulation holds, say) still counts, and so does a CPU this process's own threads took.
struct StallMeasurement {
    qint64 worstMs = 0;
    qint64 worstOwnMs = 0;
    qint64 elapsedMs = 0;
    bool waitsKnown = false;  // false: no schedstat, the machine's waits are not left out
};

// The stall measurement: a 10 ms GUI timer over LEME_STALL_SECONDS (else `defaultMs`) of wall
// time, on a plain event loop (QTest::qWait sleeps between its rounds and would add its own
// stalls).
inline StallMeasurement measureStalls(qint64 defaultMs) {
    constexpr qint64 kIntervalMs = 10;
    const qint64 durationMs = qEnvironmentVariableIntValue("LEME_STALL_SECONDS") > 0
                                  ? qEnvironmentVariableIntValue("LEME_STALL_SECONDS") * 1000
                                  : defaultMs;
    StallMeasurement found;
    leme::MachineWaits machineWaits;
    found.waitsKnown = machineWaits.known();
    QElapsedTimer clock;
    clock.start();
    qint64 expected = kIntervalMs;
    qint64 previousFire = 0;
    double previousBusy = guiBusyMs;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(int(kIntervalMs));
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.elapsed();
        const qint64 late = std::max<qint64>(0, now - expected);
        double own = double(late) - machineWaits.since(double(now - previousFire));
        if (guiBusyMs >= 0.0) own = std::min(own, guiBusyMs - previousBusy);
        const auto ownMs = static_cast<qint64>(std::max(0.0, own));
        if (late > found.worstMs) found.worstMs = late;
        if (ownMs > found.worstOwnMs) {
            found.worstOwnMs = ownMs;
            const qint64 windowStart = traceClock().elapsed() - late - kIntervalMs;
            worstWindow.clear();
            for (const TracedEvent& event : recentEvents)
                if (event.endMs >= windowStart) worstWindow.push_back(event);
        }
        expected = now + kIntervalMs;
        previousFire = now;
        previousBusy = guiBusyMs;
    });
    probe.start();
    QEventLoop loop;
    QTimer::singleShot(int(durationMs), &loop, &QEventLoop::quit);
    loop.exec();
    probe.stop();
    found.elapsedMs = clock.elapsed();
    return found;
}

// A mouse event as a user's hand makes it (press, move with the button held, release).
inline void mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent event(type, at, w->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &event);
}

inline QString scenarioPath(const char* name) {
    return QDir(QStringLiteral(LEME_SOURCE_DIR))
        .filePath(QStringLiteral("scenarios/") + QLatin1String(name));
}

// Settings in a throwaway folder, so tests neither read nor change the user's.
inline void useTemporarySettings(QTemporaryDir& dir) {
    QCoreApplication::setOrganizationName(QStringLiteral("LemeTests"));
    QCoreApplication::setApplicationName(QStringLiteral("leme-tests"));
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
}

// A GUI test's process loads Mesa whenever OpenGL is there: on xcb, and offscreen too when a
// display is set (Qt's offscreen platform then finds GLX; the 3D views' probe in the workbench
// makes a context). In a sanitizer build, load the GL driver now with a throwaway context and keep
// it loaded to the end, so that LeakSanitizer's report at exit names its libraries
// (tests/gl_driver_pin.h). Nothing happens in the ordinary build or without OpenGL.
inline void pinGlDriverForLeakReport() {
    if (!leme::kSanitizerBuild) return;
    QOpenGLContext context;
    if (context.create()) leme::test::pinGlDriverLibraries();
}

// Opens `path` and waits as openAndWait; *heldTurns counts the event-loop turns meanwhile
// in which the window's painting was held (MainWindow::holdPainting).
inline bool openCountingHeldTurns(MainWindow& window, const QString& path, int* heldTurns) {
    *heldTurns = 0;
    QTimer watch;
    QObject::connect(&watch, &QTimer::timeout, &window,
                     [&window, heldTurns] { *heldTurns += !window.updatesEnabled(); });
    watch.start(0);
    window.setReportErrorsToStderr(true);
    QSignalSpy loaded(&window, &MainWindow::scenarioLoaded);
    window.openScenario(path);
    return loaded.wait(60000) && loaded.front().front().toBool();
}

inline bool openAndWait(MainWindow& window, const QString& path, int timeoutMs = 60000) {
    window.setReportErrorsToStderr(true);  // a message box would wait for a click forever
    QSignalSpy loaded(&window, &MainWindow::scenarioLoaded);
    window.openScenario(path);
    if (!loaded.wait(timeoutMs)) return false;
    return loaded.front().front().toBool();
}

// The kernel's text of a field (or "!" + why it failed), read on the simulation thread.
inline QString kernelValue(SimulationWorker& worker, const std::string& path,
                           bool* forced = nullptr) {
    auto text = std::make_shared<std::string>();
    auto isForced = std::make_shared<bool>(false);
    bool answered = false;
    worker.runTask(
        [text, isForced, path](Simulator& sim) {
            const Field* field = sim.findField(path);
            if (!field) return Result::failure("no field " + path);
            *text = field->valueText();
            *isForced = field->anyForced();
            return Result::success();
        },
        [&answered, text](const Result& r) {
            if (!r) *text = "!" + r.message;
            answered = true;
        });
    if (!QTest::qWaitFor([&answered] { return answered; }, 5000))
        return QStringLiteral("!no answer");
    if (forced) *forced = *isForced;
    return QString::fromStdString(*text);
}

using leme::EventCounter;  // tests/event_counter.h

// An application that times every event the GUI thread dispatches, so a stall measurement that
// fails says what was slow (LEME_TIMED_TEST_MAIN instead of QTEST_MAIN).
class TimedApplication : public QApplication {
  public:
    TimedApplication(int& argc, char** argv) : QApplication(argc, argv) { guiBusyMs = 0.0; }
    bool notify(QObject* receiver, QEvent* event) override {
        // Qt calls notify() on every thread that sends an event (the 3D views' render threads
        // too); only the GUI thread's are timed, as the records below are the GUI thread's.
        if (QThread::currentThread() != thread()) return QApplication::notify(receiver, event);
        // Taken before: the receiver may be gone after (a deferred delete).
        const QMetaObject* meta = receiver->metaObject();
        const QMetaObject* parentMeta =
            receiver->parent() ? receiver->parent()->metaObject() : nullptr;
        const int type = event->type();
        QElapsedTimer clock;
        clock.start();
        const double cpuBefore = threadCpuMs();
        ++depth_;
        const bool result = QApplication::notify(receiver, event);
        --depth_;
        const qint64 ms = clock.elapsed();
        if (depth_ == 0) guiBusyMs += double(clock.nsecsElapsed()) / 1e6;
        const double cpuMs = threadCpuMs() - cpuBefore;
        if (ms >= 1) {
            std::string key = std::string(meta->className());
            if (parentMeta) key += std::string(" in ") + parentMeta->className();
            key += " event " + std::to_string(type);
            recentEvents.push_back({traceClock().elapsed(), ms, cpuMs, key});
            if (recentEvents.size() > 64) recentEvents.pop_front();
            Slow& slow = slowest_[key];
            slow.worstMs = std::max(slow.worstMs, ms);
            slow.all.push_back(ms);
            slow.cpu.push_back(cpuMs);
            if (ms >= kSlowMs) ++slow.count;
        }
        return result;
    }

    // Forgets what came before a measurement (loading, the first frames' shader compiles).
    void forgetSlowest() { slowest_.clear(); }

    void printSlowest() const {
        for (const TracedEvent& event : worstWindow)
            std::printf("in the worst late window: %s, %lld ms (CPU %.1f ms), ended at %lld ms\n",
                        event.what.c_str(), static_cast<long long>(event.durationMs), event.cpuMs,
                        static_cast<long long>(event.endMs));
        for (auto [key, slow] : slowest_) {
            if (slow.count == 0) continue;
            // The median and the 90th percentile of the events that took a millisecond or more.
            std::sort(slow.all.begin(), slow.all.end());
            std::sort(slow.cpu.begin(), slow.cpu.end());
            const auto at = [&](double q) {
                return static_cast<long long>(
                    slow.all[std::size_t(q * double(slow.all.size() - 1))]);
            };
            // The GUI thread's own CPU time in them: far below the wall time, it was waiting.
            const auto cpuAt = [&](double q) {
                return slow.cpu[std::size_t(q * double(slow.cpu.size() - 1))];
            };
            std::printf(
                "slow GUI event: %s, worst %lld ms, %d times >= %lld ms (of %zu >= 1 ms: "
                "median %lld, p90 %lld; the GUI thread's CPU in them median %.1f, p90 %.1f)\n",
                key.c_str(), static_cast<long long>(slow.worstMs), slow.count,
                static_cast<long long>(kSlowMs), slow.all.size(), at(0.5), at(0.9), cpuAt(0.5),
                cpuAt(0.9));
        }
    }

  private:
    static constexpr qint64 kSlowMs = 8;
    struct Slow {
        qint64 worstMs = 0;
        int count = 0;
        std::vector<qint64> all;
        std::vector<double> cpu;
    };
    static double threadCpuMs() {
        timespec now{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
        return double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
    }
    std::map<std::string, Slow> slowest_;
    int depth_ = 0;  // of the events being dispatched: 0 outside them
};

}  // namespace leme::gui::testing

#define LEME_TIMED_TEST_MAIN(TestObject)                      \
    int main(int argc, char** argv) {                         \
        leme::gui::testing::TimedApplication app(argc, argv); \
        TestObject test;                                      \
        const int failures = QTest::qExec(&test, argc, argv); \
        app.printSlowest();                                   \
        return failures;                                      \
    }
