#pragma once
// The thread a 3D view's Qt 3D engine runs on, so Mesa's software rasterizer (no GPU) never
// holds up the GUI thread. In Qt 6.4 a Qt3DWindow renders inside its frame step on the GUI
// thread; here the aspect engine lives on this thread in Manual run mode and steps a frame only
// when the view asks for one.
//
// The scene's nodes (the frontend) stay GUI-thread objects, so the views keep building and
// changing them as plain Qt objects. Qt 3D reads and writes them only inside a frame step (and in
// the queued work it posts to its own thread), and this thread does both with frontendMutex()
// held; the GUI thread holds the same mutex while it changes nodes (SceneChange). A frame in
// progress therefore makes the GUI wait or, for the feeder, skip an update, never the reverse.
// The scene ends on this thread too, under the mutex, before the engine: Qt 3D expects its
// nodes gone while the engine that knows them still stands (as a Qt3DWindow's do).

#include <QSharedPointer>
#include <QThread>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>

namespace Qt3DCore {
class QEntity;
}

namespace leme::views {

class SceneRenderThread : public QThread {
    Q_OBJECT
  public:
    // The thread's niceness (Linux sets it per thread): ten steps below the GUI thread's.
    static constexpr int kNiceness = 10;
    static constexpr int kLaterStepMs = 2;
    static constexpr int kStepsBeforeSlow = 50;
    static constexpr int kSlowStepMs = 50;

    // `root` holds the whole scene: the render settings (frame graph) and every entity. Its
    // nodes are read and written only with `frontend` held.
    SceneRenderThread(QSharedPointer<Qt3DCore::QEntity> root,
                      std::shared_ptr<std::recursive_mutex> frontend, QObject* parent = nullptr);
    ~SceneRenderThread() override;

    // Steps frames while a capture is in flight: it takes a step to draw and one to come back,
    // and it completes on the GUI thread (Qt 3D posts the image there), which then ends the
    // flight. Past the first two steps of a flight the steps are spaced out, since a frame drawn
    // meanwhile is not the one shown.
    void setCaptureInFlight(bool inFlight);
    // Ends the scene and the engine on this thread (where its GL context lives) and joins it.
    void stop();

    // Qt 3D's render aspect leaves a call for the GUI thread when its engine starts (a helper
    // that makes a surface for the cleanup) which must not run after the engine ended. True
    // once the GUI thread has run it; until then a view that goes calls whenGuiCaughtUp() with
    // its own end instead of stop().
    bool guiCaughtUp() const;
    void whenGuiCaughtUp(std::function<void()> end);
    // The end given to whenGuiCaughtUp(), taken to be run now: the application ends first.
    std::function<void()> takeWhenGuiCaughtUp();

  protected:
    void run() override;

  private:
    struct GuiQueue {  // what the GUI thread has run of the thread's calls; GUI-thread side
        bool caughtUp = false;
        std::function<void()> whenCaughtUp;
    };
    QSharedPointer<Qt3DCore::QEntity> root_;
    std::shared_ptr<GuiQueue> guiQueue_ = std::make_shared<GuiQueue>();
    std::shared_ptr<std::recursive_mutex> frontendMutex_;  // may outlive the view
    std::mutex wakeMutex_;
    std::condition_variable wakeUp_;
    bool stopping_ = false;
    bool inFlight_ = false;     // all three guarded by wakeMutex_
    unsigned long flight_ = 0;  // counts the captures
};

}  // namespace leme::views
