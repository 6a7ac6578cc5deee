#include "views/3d/scene_render_thread.h"

#include <sys/resource.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QMessageLogContext>
#include <Qt3DCore/QAspectEngine>
#include <Qt3DCore/QEntity>
#include <Qt3DRender/QRenderAspect>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <utility>

namespace leme::views {

namespace {

// QAspectEngine::setRootEntity() parents the root to the engine, which cannot be done across
// threads: Qt warns and the root stays unparented, held by the engine's shared pointer as it
// should be. Only that warning, from a render thread, is dropped, by a filter installed once on
// the GUI thread before the first render thread starts: swapping the handler around each
// setRootEntity() raced with the GUI thread's own messages (ThreadSanitizer, tsan preset).
constexpr char kCrossThreadParent[] =
    "QObject::setParent: Cannot set parent, new parent is in a different thread";
std::atomic<QtMessageHandler> handlerBeforeFilter{nullptr};

void dropCrossThreadParentWarning(QtMsgType type, const QMessageLogContext& context,
                                  const QString& message) {
    if (type == QtWarningMsg && qobject_cast<SceneRenderThread*>(QThread::currentThread()) &&
        message == QLatin1String(kCrossThreadParent))
        return;
    if (const QtMessageHandler before = handlerBeforeFilter.load()) {
        before(type, context, message);
    } else {  // a message from another thread while the filter was being installed
        std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, message)));
    }
}

void installCrossThreadParentFilter() {
    static std::once_flag installed;
    std::call_once(installed, [] {
        handlerBeforeFilter = qInstallMessageHandler(dropCrossThreadParentWarning);
    });
}

}  // namespace

SceneRenderThread::SceneRenderThread(QSharedPointer<Qt3DCore::QEntity> root,
                                     std::shared_ptr<std::recursive_mutex> frontend,
                                     QObject* parent)
    : QThread(parent), root_(std::move(root)), frontendMutex_(std::move(frontend)) {
    setObjectName(QStringLiteral("leme-3d"));
    installCrossThreadParentFilter();  // here, on the GUI thread, before run()
}

SceneRenderThread::~SceneRenderThread() { stop(); }

void SceneRenderThread::setCaptureInFlight(bool inFlight) {
    {
        const std::lock_guard lock(wakeMutex_);
        inFlight_ = inFlight;
        if (inFlight) ++flight_;
    }
    wakeUp_.notify_one();
}

bool SceneRenderThread::guiCaughtUp() const { return guiQueue_->caughtUp; }

void SceneRenderThread::whenGuiCaughtUp(std::function<void()> end) {
    guiQueue_->whenCaughtUp = std::move(end);
}

std::function<void()> SceneRenderThread::takeWhenGuiCaughtUp() {
    return std::exchange(guiQueue_->whenCaughtUp, {});
}

void SceneRenderThread::stop() {
    if (!isRunning()) return;
    {
        const std::lock_guard lock(wakeMutex_);
        stopping_ = true;
    }
    wakeUp_.notify_one();
    wait();
}

void SceneRenderThread::run() {
    // Below the GUI thread, so a frame never delays what the user does; the rasterizer's threads,
    // which Mesa starts from this one, inherit it.
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kNiceness);
    Qt3DCore::QAspectEngine engine;
    // The render aspect's automatic submission renders inside processFrame(), on this thread.
    engine.registerAspect(new Qt3DRender::QRenderAspect);
    engine.setRunMode(Qt3DCore::QAspectEngine::Manual);
    {
        const std::lock_guard frontend(*frontendMutex_);
        engine.setRootEntity(root_);
    }
    // Posted after the render aspect's own call to the GUI thread, so it runs after it.
    QMetaObject::invokeMethod(
        QCoreApplication::instance(),
        [queue = guiQueue_] {
            queue->caughtUp = true;
            if (queue->whenCaughtUp) std::exchange(queue->whenCaughtUp, {})();
        },
        Qt::QueuedConnection);
    unsigned long flight = 0;
    int steps = 0;  // of this flight
    for (;;) {
        {
            std::unique_lock lock(wakeMutex_);
            wakeUp_.wait(lock, [this] { return stopping_ || inFlight_; });
            if (stopping_) break;
            if (flight_ != flight) {
                flight = flight_;
                steps = 0;
            }
        }
        ++steps;
        if (steps > kStepsBeforeSlow)
            QThread::msleep(kSlowStepMs);  // a capture that does not come: do not spin
        else if (steps > 2)
            QThread::msleep(kLaterStepMs);
        {
            const std::lock_guard frontend(*frontendMutex_);
            // Qt 3D posts work to its own thread (nodes created since the last step): it too
            // reads the frontend, so it runs here, with the frontend held.
            QCoreApplication::sendPostedEvents();
            engine.processFrame();
        }
        // Between two steps the GUI thread gets its turn at the frontend.
        QThread::yieldCurrentThread();
    }
    const std::lock_guard frontend(*frontendMutex_);
    root_.reset();
    engine.setRootEntity(Qt3DCore::QEntityPtr());  // the last hold: the scene goes now
    QCoreApplication::sendPostedEvents();
}

}  // namespace leme::views
