// Does ThreadSanitizer see the order Qt gives two threads (the tsan preset, scripts/tsan-qt.sh)?
//   qt_handover ordered: a value written on a QThread is read on the main thread in a slot the
//     thread queued after the write (a posted event), then the thread is waited for. Qt orders
//     both; with Debian's uninstrumented libQt6Core TSan reports Qt's own QWaitCondition and
//     posted-event hand-overs, with the instrumented one nothing.
//   qt_handover race: the same value read with nothing in between: TSan must report it. The two
//     threads meet through relaxed atomics, which order nothing: the read waits until the writes
//     are done, and the thread stays until the read is done. Without that, a thread that started
//     late (under load) was ordered after the read by Qt's own locks at its start, or one that
//     ended first was ordered before it on its way out: no report.

#include <QCoreApplication>
#include <QThread>
#include <QTimer>
#include <atomic>
#include <cstdio>
#include <cstring>

namespace {
int shared = 0;
std::atomic<bool> written{false};
std::atomic<bool> readDone{false};
}  // namespace

int main(int argc, char** argv) {
    if (argc != 2 || (std::strcmp(argv[1], "ordered") != 0 && std::strcmp(argv[1], "race") != 0)) {
        std::fprintf(stderr, "usage: qt_handover ordered|race\n");
        return 2;
    }
    const bool ordered = std::strcmp(argv[1], "ordered") == 0;
    QCoreApplication app(argc, argv);
    QThread* thread = QThread::create([&] {
        for (int i = 1; i <= 100000; ++i) shared = i;
        if (ordered) {
            QMetaObject::invokeMethod(
                &app, [&] { app.exit(shared == 100000 ? 0 : 1); }, Qt::QueuedConnection);
        } else {
            written.store(true, std::memory_order_relaxed);
            while (!readDone.load(std::memory_order_relaxed)) QThread::yieldCurrentThread();
        }
    });
    thread->start();
    if (!ordered) {
        QTimer::singleShot(0, &app, [&] {
            while (!written.load(std::memory_order_relaxed)) QThread::yieldCurrentThread();
            const int seen = shared;  // unordered read
            readDone.store(true, std::memory_order_relaxed);
            app.exit(seen >= 0 ? 0 : 1);
        });
    }
    const int status = app.exec();
    thread->wait();
    delete thread;
    std::printf("qt_handover %s: read %d\n", argv[1], shared);
    return status;
}
