#pragma once
// The common frame of the 3D views: a Qt 3D scene drawn on a render thread of its own
// (scene_render_thread.h) into an offscreen target, its frames shown in a plain widget (so the
// workbench can dock it and the GUI thread never waits for Mesa), a camera with orbit/zoom/pan
// controls and a home position, and frame capture for screenshots and tests. The frame graph
// draws the opaque scene first, then the translucent shapes (shadow cone, masks, layers) back to
// front, so they blend over whatever lies behind them. Without a GPU the target is smaller than
// the widget and the frame is stretched over it (renderScale() in opengl_renderer.h).
//
// The scene's nodes are GUI-thread objects; change them only with a SceneChange held
// (scene_change.h). The views' own setters take it.

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QSharedPointer>
#include <QTimer>
#include <QVector3D>
#include <QWidget>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

class QLabel;
class QOffscreenSurface;
class QToolBar;

namespace Qt3DCore {
class QEntity;
}
namespace Qt3DRender {
class QCamera;
class QClearBuffers;
class QLayer;
class QRenderCapture;
class QRenderCaptureReply;
class QRenderSurfaceSelector;
class QTexture2D;
}  // namespace Qt3DRender

namespace leme::views {

class CameraController;
class FrameSurface;
class SceneRenderThread;

class Scene3DWidget : public QWidget {
    Q_OBJECT
  public:
    static constexpr float kDefaultFieldOfView = 40.0f;  // deg, vertical
    static constexpr int kRetryMs = 2;  // a change or a frame put off while a frame is drawn

    explicit Scene3DWidget(QWidget* parent = nullptr);
    ~Scene3DWidget() override;

    Qt3DRender::QCamera* camera() const { return camera_; }
    QColor clearColour() const { return clearColour_; }

    // Back to the position the view opened with.
    void resetView();
    // Asks for a frame of the scene as it is now; frameShown() when it is on the screen.
    void requestFrame();
    // The frame on the screen, as drawn (renderScale() of the widget's pixels); null before one.
    QImage lastFrame() const;
    // Renders and waits for a frame of the scene as it is now, stretched to the widget's pixels;
    // a null image when none came within the timeout (no GL).
    QImage captureFrame(int timeoutMilliseconds = 10000);
    // captureFrame() written as PNG; false when no frame came or the file could not be written.
    bool saveScreenshot(const QString& path, int timeoutMilliseconds = 10000);
    // Where a scene point (world frame) lands in a captured frame, in its pixels.
    QPointF projectToFrame(const QVector3D& world, const QSize& frameSize) const;
    // The ray (origin, unit direction; world frame) under a point of the surface, in its
    // logical pixels: what a mouse drag follows.
    void rayThrough(const QPointF& windowPoint, QVector3D& origin, QVector3D& direction) const;
    QToolBar* toolBar() const { return toolBar_; }
    // The widget the frames appear on and the mouse acts on.
    QWidget* surfaceWidget() const;
    // The fraction of the window's width and height the scene is drawn at (1: every pixel).
    double renderScale() const { return renderScale_; }
    // The line under the scene: exact values while dragging, the screenshot's file.
    QLabel* statusLabel() const { return status_; }
    // Asks for a PNG file name and saves the next frame there.
    void chooseScreenshotFile();

    // What the render thread holds while it draws a frame (SceneChange takes it on the GUI
    // thread); a test holds it from another thread to play a long frame.
    std::recursive_mutex& sceneMutex();

  Q_SIGNALS:
    // A new frame is on the screen.
    void frameShown();

  protected:
    Qt3DCore::QEntity* sceneRoot() const { return root_; }
    // Runs `change` with the scene held, now if no frame is being drawn, else in a moment (in
    // order with the others put off): for what must not make the GUI wait, such as a resize.
    void changeWhenFree(std::function<void()> change);
    void setHomeView(const QVector3D& position, const QVector3D& viewCentre, const QVector3D& up);
    void setClearColour(const QColor& colour);
    void setCameraSpeeds(float linear, float look);
    // Off while a handle is dragged or the camera is tied to a sensor or the Sun.
    void setCameraControlEnabled(bool enabled);
    void setFieldOfView(float degrees);
    // Puts every entity drawn with a translucent UnlitMaterial into the second, blended pass;
    // the views call it once their scene is built.
    void sortTranslucentEntities();

    bool eventFilter(QObject* watched, QEvent* event) override;
    void showEvent(QShowEvent* event) override;

  private:
    friend class SceneChange;
    // The outermost SceneChange ended: a frame is wanted.
    void sceneChanged();
    void startRendering();
    void takeFrame();
    void runDeferred();
    // The target follows the surface's size.
    void fitTarget();

    std::shared_ptr<std::recursive_mutex> sceneMutex_ = std::make_shared<std::recursive_mutex>();
    // Before the scene: its surface selector watches it to the end.
    std::unique_ptr<QOffscreenSurface> offscreen_;
    // Render settings, camera and scene; the render thread takes it over when it starts.
    QSharedPointer<Qt3DCore::QEntity> engineRoot_;
    Qt3DCore::QEntity* root_;
    Qt3DRender::QCamera* camera_;
    CameraController* controller_;
    Qt3DRender::QRenderSurfaceSelector* surfaceSelector_ = nullptr;
    Qt3DRender::QClearBuffers* clearBuffers_ = nullptr;
    Qt3DRender::QRenderCapture* capture_ = nullptr;
    Qt3DRender::QLayer* translucentLayer_;
    Qt3DRender::QTexture2D* targetColour_ = nullptr;
    Qt3DRender::QTexture2D* targetDepth_ = nullptr;
    std::unique_ptr<SceneRenderThread> renderThread_;
    Qt3DRender::QRenderCaptureReply* pending_ = nullptr;  // the frame being drawn
    std::vector<Qt3DRender::QRenderCaptureReply*> shownReplies_;
    std::vector<std::function<void()>> deferred_;
    QTimer retry_;
    quint64 pendingSerial_ = 0;  // frames asked for, this one included
    quint64 shownSerial_ = 0;
    bool changedSincePending_ = false;
    int changeDepth_ = 0;  // SceneChanges held on the GUI thread
    double renderScale_ = 1.0;
    QToolBar* toolBar_;
    QLabel* status_;
    FrameSurface* surface_ = nullptr;
    QColor clearColour_{18, 22, 34};
    QVector3D homePosition_{5.0f, 5.0f, 5.0f};
    QVector3D homeViewCentre_;
    QVector3D homeUp_{0.0f, 0.0f, 1.0f};
};

}  // namespace leme::views
