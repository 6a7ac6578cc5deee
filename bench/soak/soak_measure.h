#pragma once
// What the soak measures besides its own counters: the process's memory (/proc/self/status),
// every GUI event timed (the slowest of a minute is named), an exception escaping an event
// handler (a failure), and Qt's warnings.

#include <QApplication>
#include <QElapsedTimer>
#include <QString>
#include <cstdio>
#include <ctime>
#include <exception>

namespace leme::soak {

// A value in kB of /proc/self/status ("VmRSS", "VmHWM"), or -1.
long readStatusKb(const char* key);

// The heap in use (allocated and not yet freed), in kB: the sanitizer allocator's count in an
// ASan build, glibc's otherwise. Unlike VmRSS it holds neither ASan's quarantine of freed blocks
// nor what the allocator keeps for reuse, so its growth is memory something still holds.
long heapInUseKb();

// The free memory glibc's allocator holds for reuse (kB), then VmRSS once it has given it back
// (malloc_trim): what of VmRSS's growth is the allocator's keeping, not memory in use. At the
// end of a run only, since it changes what it measures. -1 in an ASan build.
long allocatorFreeKb();
long residentAfterTrimKb();

// Every event the GUI thread dispatches is timed; the slowest of each minute is named in the
// minute's line (bounded: one entry a minute). An exception escaping an event is a failure.
class SoakApplication : public QApplication {
  public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override {
        const char* cls = receiver->metaObject()->className();
        const int type = int(event->type());
        const QString name = receiver->objectName();
        // Taken before: the receiver may be gone after its event (a timer deleting itself).
        const QObject* holder = receiver->parent();
        const char* holderClass = holder ? holder->metaObject()->className() : nullptr;
        QElapsedTimer clock;
        clock.start();
        const qint64 cpuBefore = traceMs > 0 ? threadCpuUs() : 0;
        ++depth_;
        bool result = false;
        try {
            result = QApplication::notify(receiver, event);
        } catch (const std::exception& e) {
            std::fprintf(stderr,
                         "soak: FAILURE: exception from an event handler (%s, event %d): %s\n", cls,
                         type, e.what());
            failed = true;
        } catch (...) {
            std::fprintf(stderr, "soak: FAILURE: unknown exception from an event handler (%s)\n",
                         cls);
            failed = true;
        }
        --depth_;
        const qint64 ms = clock.elapsed();
        if (traceMs > 0 && ms >= traceMs) {
            // A bare QWidget (a dock's inside) or one of Qt's own (a scroll area's viewport) is
            // named by what holds it.
            const bool anonymous = name.isEmpty() || name.startsWith(QLatin1String("qt_"));
            const QString within = anonymous && holderClass
                                       ? QStringLiteral(" in %1").arg(QLatin1String(holderClass))
                                       : QString();
            // The GUI thread's own CPU time in it: the rest it waited (for a CPU, or a lock).
            const qint64 cpuMs = (threadCpuUs() - cpuBefore) / 1000;
            std::fprintf(stderr,
                         "soak: %.1f s (monotonic %.3f s at its start): slow event %lld ms (%lld "
                         "on the CPU) at depth %d: %s%s%s event %d\n",
                         double(sinceStart_.elapsed()) / 1000.0,
                         double(clock.msecsSinceReference()) / 1000.0, static_cast<long long>(ms),
                         static_cast<long long>(cpuMs), depth_, cls,
                         name.isEmpty() ? "" : qPrintable(QStringLiteral(" \"%1\"").arg(name)),
                         qPrintable(within), type);
        }
        if (ms > slowestMs) {
            slowestMs = ms;
            slowest = QStringLiteral("%1%2 event %3")
                          .arg(QLatin1String(cls),
                               name.isEmpty() ? QString() : QStringLiteral(" \"%1\"").arg(name))
                          .arg(type);
        }
        if (ms >= 1000)
            std::fprintf(stderr, "soak: a GUI event took %lld ms: %s%s event %d\n",
                         static_cast<long long>(ms), cls,
                         name.isEmpty() ? "" : qPrintable(QStringLiteral(" \"%1\"").arg(name)),
                         type);
        return result;
    }
    qint64 slowestMs = 0;  // this minute's slowest event (an event holding a dialog's loop too)
    QString slowest;
    bool failed = false;
    // LEME_SOAK_SLOW_MS=N prints every event of N ms or more, nested ones first (the depth
    // says which holds which), to find where a stall's time goes.
    qint64 traceMs = qEnvironmentVariableIntValue("LEME_SOAK_SLOW_MS");

  private:
    static qint64 threadCpuUs() {
        timespec t{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return qint64(t.tv_sec) * 1000000 + t.tv_nsec / 1000;
    }
    int depth_ = 0;
    QElapsedTimer sinceStart_ = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
};

// Counts Qt's warnings and prints each distinct text once; aborts on a fatal one.
void messageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message);
int qtWarningCount();

}  // namespace leme::soak
