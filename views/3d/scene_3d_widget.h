#pragma once
// The common frame of the 3D views: a Qt3DWindow inside a QWidget (so the workbench can dock it),
// a camera with orbit/zoom/pan controls and a home position, and frame capture for screenshots
// and tests. The frame graph draws the opaque scene first, then the translucent shapes (shadow
// cone, masks, layers) back to front, so they blend over whatever lies behind them.
// Without a GPU the scene is drawn into a smaller offscreen target and stretched over the window
// (renderScale() in opengl_renderer.h).

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QVector3D>
#include <QWidget>

class QLabel;
class QToolBar;

namespace Qt3DCore {
class QEntity;
}
namespace Qt3DRender {
class QCamera;
class QClearBuffers;
class QFrameGraphNode;
class QLayer;
class QRenderCapture;
class QRenderCaptureReply;
class QRenderTarget;
class QTexture2D;
}  // namespace Qt3DRender
namespace Qt3DExtras {
class Qt3DWindow;
class QOrbitCameraController;
}  // namespace Qt3DExtras

namespace leme::views {

class Scene3DWidget : public QWidget {
    Q_OBJECT
  public:
    static constexpr float kDefaultFieldOfView = 40.0f;  // deg, vertical

    explicit Scene3DWidget(QWidget* parent = nullptr);
    ~Scene3DWidget() override;

    Qt3DRender::QCamera* camera() const { return camera_; }
    Qt3DExtras::Qt3DWindow* window3d() const { return window_; }
    QColor clearColour() const { return clearColour_; }

    // Back to the position the view opened with.
    void resetView();
    // Asks for the next rendered frame; the reply (owned by the caller) emits completed().
    Qt3DRender::QRenderCaptureReply* requestCapture();
    // Renders and waits for one frame; a null image when none came within the timeout (no GL).
    QImage captureFrame(int timeoutMilliseconds = 10000);
    // captureFrame() written as PNG; false when no frame came or the file could not be written.
    bool saveScreenshot(const QString& path, int timeoutMilliseconds = 10000);
    // Where a scene point (world frame) lands in a captured frame, in its pixels.
    QPointF projectToFrame(const QVector3D& world, const QSize& frameSize) const;
    // The ray (origin, unit direction; world frame) under a point of the 3D window, in its
    // logical pixels: what a mouse drag follows.
    void rayThrough(const QPointF& windowPoint, QVector3D& origin, QVector3D& direction) const;
    QToolBar* toolBar() const { return toolBar_; }
    // The widget that holds the native 3D window, where the rendered frame appears.
    QWidget* surfaceWidget() const { return container_; }
    // The fraction of the window's width and height the scene is drawn at (1: every pixel).
    double renderScale() const { return renderScale_; }
    // The line under the scene: exact values while dragging, the screenshot's file.
    QLabel* statusLabel() const { return status_; }
    // Asks for a PNG file name and saves the next frame there.
    void chooseScreenshotFile();

  protected:
    Qt3DCore::QEntity* sceneRoot() const { return root_; }
    void setHomeView(const QVector3D& position, const QVector3D& viewCentre, const QVector3D& up);
    void setClearColour(const QColor& colour);
    void setCameraSpeeds(float linear, float look);
    // Off while a handle is dragged or the camera is tied to a sensor or the Sun.
    void setCameraControlEnabled(bool enabled);
    void setFieldOfView(float degrees);
    // Puts every entity drawn with a translucent UnlitMaterial into the second, blended pass;
    // the views call it once their scene is built.
    void sortTranslucentEntities();

  private:
    // The smaller target, sized to follow the window.
    void buildScaledTarget(Qt3DRender::QFrameGraphNode* surface);
    void fitScaledTarget();

    Qt3DExtras::Qt3DWindow* window_;
    Qt3DCore::QEntity* root_;
    Qt3DRender::QCamera* camera_;
    Qt3DExtras::QOrbitCameraController* controller_;
    Qt3DRender::QClearBuffers* clearBuffers_;
    Qt3DRender::QRenderCapture* capture_;
    Qt3DRender::QLayer* translucentLayer_;
    Qt3DRender::QLayer* stretchedLayer_;  // the quad that shows the smaller target
    Qt3DRender::QRenderTarget* scaledTarget_ = nullptr;
    Qt3DRender::QTexture2D* scaledColour_ = nullptr;
    Qt3DRender::QTexture2D* scaledDepth_ = nullptr;
    double renderScale_ = 1.0;
    bool scaled_ = false;
    QToolBar* toolBar_;
    QLabel* status_;
    QWidget* container_ = nullptr;
    QColor clearColour_{18, 22, 34};
    QVector3D homePosition_{5.0f, 5.0f, 5.0f};
    QVector3D homeViewCentre_;
    QVector3D homeUp_{0.0f, 0.0f, 1.0f};
};

}  // namespace leme::views
