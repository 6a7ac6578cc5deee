#include "views/3d/scene_3d_widget.h"

#include <QAction>
#include <QCoreApplication>
#include <QEventLoop>
#include <QFileDialog>
#include <QLabel>
#include <QMatrix4x4>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QSurfaceFormat>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <Qt3DCore/QEntity>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QRenderTarget>
#include <Qt3DRender/QRenderTargetOutput>
#include <Qt3DRender/QRenderTargetSelector>
#include <Qt3DRender/QSortPolicy>
#include <Qt3DRender/QTechniqueFilter>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QViewport>
#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <utility>

#include "views/3d/camera_controller.h"
#include "views/3d/forward_effect.h"
#include "views/3d/frame_surface.h"
#include "views/3d/opengl_renderer.h"
#include "views/3d/scene_change.h"
#include "views/3d/scene_render_thread.h"
#include "views/3d/unlit_material.h"

namespace leme::views {

namespace {

// Qt 6.4 defaults to its RHI renderer, which wants Vulkan-style shaders with Qt's private uniform
// block layouts; our annotation shaders are plain GLSL 3.2, so ask for the OpenGL renderer unless
// the user chose one. The render aspect reads it when its thread starts.
QSurfaceFormat sceneFormat() {
    if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setVersion(4, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    // Qt 3D's context takes the default format, as a Qt3DWindow sets it.
    QSurfaceFormat::setDefaultFormat(format);
    return format;
}

// The render threads whose view went before the GUI thread caught up with them (see
// ~Scene3DWidget). Each ends once the GUI thread has, or else as the application ends, before its
// display connection goes (QGuiApplication's destructor runs the post routines first): a frame
// still drawing then crashed in Mesa's doneCurrent at the exit of test_gui_binding under ASan,
// where a view's first frame takes more than a second.
std::set<SceneRenderThread*>& orphanedRenderThreads() {
    static std::set<SceneRenderThread*> threads;
    return threads;
}

void endOrphanedRenderThreads() {
    while (!orphanedRenderThreads().empty()) {
        SceneRenderThread* thread = *orphanedRenderThreads().begin();
        if (std::function<void()> end = thread->takeWhenGuiCaughtUp()) {
            end();  // stops and deletes the thread, and takes it from the set
        } else {
            orphanedRenderThreads().erase(thread);
        }
    }
}

void orphanRenderThread(SceneRenderThread* thread) {
    static const bool endsWithTheApplication = (qAddPostRoutine(endOrphanedRenderThreads), true);
    (void)endsWithTheApplication;
    orphanedRenderThreads().insert(thread);
}

Qt3DRender::QTechniqueFilter* makeForwardFilter(Qt3DRender::QFrameGraphNode* parent) {
    auto* techniques = new Qt3DRender::QTechniqueFilter(parent);
    techniques->addMatch(forwardFilterKey());
    return techniques;
}

Qt3DRender::QTexture2D* makeTargetTexture(Qt3DRender::QAbstractTexture::TextureFormat format,
                                          Qt3DCore::QNode* parent) {
    auto* texture = new Qt3DRender::QTexture2D(parent);
    texture->setFormat(format);
    texture->setGenerateMipMaps(false);
    texture->setMinificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    texture->setSize(64, 64);
    return texture;
}

// The target's colour as a window would show it: translucent shapes blend their alpha into the
// target's too, which a window ignores and an image must not keep (it would show the dock's
// background through the Earth).
QImage opaque(const QImage& frame) {
    if (frame.format() != QImage::Format_ARGB32_Premultiplied &&
        frame.format() != QImage::Format_ARGB32)
        return frame.convertToFormat(QImage::Format_RGB32);
    return QImage(frame.constBits(), frame.width(), frame.height(), frame.bytesPerLine(),
                  QImage::Format_RGB32)
        .copy();
}

}  // namespace

Scene3DWidget::Scene3DWidget(QWidget* parent)
    : QWidget(parent),
      offscreen_(std::make_unique<QOffscreenSurface>()),
      engineRoot_(new Qt3DCore::QEntity),
      root_(new Qt3DCore::QEntity(engineRoot_.data())),
      camera_(new Qt3DRender::QCamera(engineRoot_.data())),
      controller_(new CameraController(camera_, this)),
      translucentLayer_(new Qt3DRender::QLayer(root_)),
      renderScale_(views::renderScale()),  // the driver's, not this view's getter
      toolBar_(new QToolBar(this)),
      status_(new QLabel(this)),
      surface_(new FrameSurface(this)) {
    offscreen_->setFormat(sceneFormat());
    offscreen_->create();
    // The frame graph: into the target (sized to the surface times the render scale), the
    // forward pass for the opaque scene, then the translucent layer sorted back to front, then
    // the capture of the finished target, which is what the surface shows.
    surfaceSelector_ = new Qt3DRender::QRenderSurfaceSelector;
    surfaceSelector_->setSurface(offscreen_.get());
    auto* targetSelector = new Qt3DRender::QRenderTargetSelector(surfaceSelector_);
    auto* target = new Qt3DRender::QRenderTarget(targetSelector);
    targetColour_ = makeTargetTexture(Qt3DRender::QAbstractTexture::RGBA8_UNorm, target);
    targetDepth_ = makeTargetTexture(Qt3DRender::QAbstractTexture::D24, target);
    auto* colour = new Qt3DRender::QRenderTargetOutput(target);
    colour->setAttachmentPoint(Qt3DRender::QRenderTargetOutput::Color0);
    colour->setTexture(targetColour_);
    auto* depth = new Qt3DRender::QRenderTargetOutput(target);
    depth->setAttachmentPoint(Qt3DRender::QRenderTargetOutput::Depth);
    depth->setTexture(targetDepth_);
    target->addOutput(colour);
    target->addOutput(depth);
    targetSelector->setTarget(target);
    auto* viewport = new Qt3DRender::QViewport(targetSelector);
    auto* cameraSelector = new Qt3DRender::QCameraSelector(viewport);
    cameraSelector->setCamera(camera_);
    auto* techniques = makeForwardFilter(cameraSelector);
    clearBuffers_ = new Qt3DRender::QClearBuffers(techniques);
    clearBuffers_->setBuffers(Qt3DRender::QClearBuffers::ColorDepthBuffer);
    clearBuffers_->setClearColor(clearColour_);
    auto* opaque = new Qt3DRender::QLayerFilter(clearBuffers_);
    opaque->addLayer(translucentLayer_);
    opaque->setFilterMode(Qt3DRender::QLayerFilter::DiscardAnyMatchingLayers);
    auto* translucent = new Qt3DRender::QLayerFilter(techniques);
    translucent->addLayer(translucentLayer_);
    translucent->setFilterMode(Qt3DRender::QLayerFilter::AcceptAnyMatchingLayers);
    auto* sort = new Qt3DRender::QSortPolicy(translucent);
    sort->setSortTypes(
        QList<Qt3DRender::QSortPolicy::SortType>{Qt3DRender::QSortPolicy::BackToFront});
    // Its own last branch, so it reads the finished target.
    capture_ = new Qt3DRender::QRenderCapture(targetSelector);
    new Qt3DRender::QNoDraw(capture_);
    auto* settings = new Qt3DRender::QRenderSettings;
    settings->setActiveFrameGraph(surfaceSelector_);
    // A frame when something changed, not continuously: without a GPU, Mesa renders in
    // software and a continuous redraw takes the CPU the simulation needs.
    settings->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
    engineRoot_->addComponent(settings);

    camera_->lens()->setPerspectiveProjection(kDefaultFieldOfView, 4.0f / 3.0f, 0.05f, 1000.0f);
    resetView();

    toolBar_->setIconSize(QSize(16, 16));
    toolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    toolBar_->addAction(tr("Reset view"), this, &Scene3DWidget::resetView);
    toolBar_->addAction(tr("Screenshot…"), this, &Scene3DWidget::chooseScreenshotFile);
    status_->setContentsMargins(4, 0, 4, 0);
    status_->hide();

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(toolBar_);
    surface_->setMinimumSize(160, 120);
    surface_->setFocusPolicy(Qt::StrongFocus);
    surface_->installEventFilter(this);
    connect(surface_, &FrameSurface::resized, this, &Scene3DWidget::fitTarget);
    retry_.setSingleShot(true);
    retry_.setInterval(kRetryMs);
    connect(&retry_, &QTimer::timeout, this, [this] {
        runDeferred();
        if (changedSincePending_ && !pending_) requestFrame();
    });
    layout->addWidget(surface_, 1);
    layout->addWidget(status_);
    fitTarget();
}

Scene3DWidget::~Scene3DWidget() {
    // The scene and its engine end on the render thread (or with engineRoot_ if it never
    // started).
    if (!renderThread_) return;
    {
        const std::lock_guard scene(*sceneMutex_);
        qDeleteAll(shownReplies_);
        delete pending_;
    }
    if (renderThread_->guiCaughtUp()) {
        renderThread_->stop();
        return;
    }
    // Gone before the GUI thread ran what Qt 3D left it at the start: the thread, the scene and
    // their surface end once it has.
    SceneRenderThread* thread = renderThread_.get();
    thread->setCaptureInFlight(false);
    orphanRenderThread(thread);
    thread->whenGuiCaughtUp(
        [thread = std::shared_ptr<SceneRenderThread>(std::move(renderThread_)),
         surface = std::shared_ptr<QOffscreenSurface>(std::move(offscreen_))]() mutable {
            orphanedRenderThreads().erase(thread.get());
            thread->stop();
            thread.reset();
            surface.reset();
        });
}

std::recursive_mutex& Scene3DWidget::sceneMutex() { return *sceneMutex_; }

QWidget* Scene3DWidget::surfaceWidget() const { return surface_; }

void Scene3DWidget::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    startRendering();
    requestFrame();
}

void Scene3DWidget::startRendering() {
    if (renderThread_ || !openGLIsAvailable()) return;  // no OpenGL: the surface says so
    renderThread_ = std::make_unique<SceneRenderThread>(std::move(engineRoot_), sceneMutex_);
    renderThread_->start();
}

void Scene3DWidget::sceneChanged() {
    changedSincePending_ = true;
    if (renderThread_ && !pending_) requestFrame();
}

void Scene3DWidget::requestFrame() {
    startRendering();
    if (!renderThread_) return;
    if (pending_) {
        changedSincePending_ = true;  // one more when this one lands
        return;
    }
    // Not a change of the scene, and never a wait: the render thread holds the scene only while
    // it draws a frame; then this is tried again in a moment.
    const std::unique_lock scene(*sceneMutex_, std::try_to_lock);
    if (!scene.owns_lock()) {
        changedSincePending_ = true;
        retry_.start();
        return;
    }
    qDeleteAll(shownReplies_);  // the capture node keeps a list of its replies
    shownReplies_.clear();
    changedSincePending_ = false;
    pending_ = capture_->requestCapture();
    ++pendingSerial_;
    connect(pending_, &Qt3DRender::QRenderCaptureReply::completed, this, &Scene3DWidget::takeFrame,
            Qt::QueuedConnection);
    renderThread_->setCaptureInFlight(true);
}

void Scene3DWidget::takeFrame() {
    if (pending_ == nullptr) return;
    renderThread_->setCaptureInFlight(false);
    surface_->setFrame(opaque(pending_->image()));  // written before completed() was sent
    shownReplies_.push_back(pending_);              // deleted with the scene held, later
    pending_ = nullptr;
    shownSerial_ = pendingSerial_;
    Q_EMIT frameShown();
    if (changedSincePending_) requestFrame();
}

void Scene3DWidget::changeWhenFree(std::function<void()> change) {
    deferred_.push_back(std::move(change));
    runDeferred();
}

void Scene3DWidget::runDeferred() {
    if (deferred_.empty()) return;
    const SceneChange change(*this, std::try_to_lock);
    if (!change.owns()) {
        retry_.start();
        return;
    }
    const auto changes = std::exchange(deferred_, {});
    for (const auto& run : changes) run();
}

QImage Scene3DWidget::lastFrame() const { return surface_->frame(); }

void Scene3DWidget::fitTarget() {
    // The size when the scene is free, not the size of the moment: a resize never waits.
    changeWhenFree([this] {
        const QSize pixels = surface_->pixelSize();
        const QSize drawn(
            std::max(1, static_cast<int>(std::lround(pixels.width() * renderScale_))),
            std::max(1, static_cast<int>(std::lround(pixels.height() * renderScale_))));
        targetColour_->setSize(drawn.width(), drawn.height());
        targetDepth_->setSize(drawn.width(), drawn.height());
        surfaceSelector_->setExternalRenderTargetSize(drawn);
        camera_->setAspectRatio(static_cast<float>(pixels.width()) /
                                static_cast<float>(std::max(1, pixels.height())));
    });
}

bool Scene3DWidget::eventFilter(QObject* watched, QEvent* event) {
    if (watched != surface_) return QWidget::eventFilter(watched, event);
    const QEvent::Type type = event->type();
    const bool mouse = type == QEvent::MouseButtonPress || type == QEvent::MouseMove ||
                       type == QEvent::MouseButtonRelease || type == QEvent::Wheel;
    if (!mouse || !controller_->enabled()) return false;
    const SceneChange change(*this);  // the camera's nodes
    switch (type) {
        case QEvent::MouseButtonPress:
            return controller_->mousePress(*static_cast<QMouseEvent*>(event));
        case QEvent::MouseMove:
            return controller_->mouseMove(*static_cast<QMouseEvent*>(event), surface_->height());
        case QEvent::MouseButtonRelease:
            return controller_->mouseRelease(*static_cast<QMouseEvent*>(event));
        default:
            return controller_->wheel(*static_cast<QWheelEvent*>(event));
    }
}

void Scene3DWidget::resetView() {
    const SceneChange change(*this);
    setFieldOfView(kDefaultFieldOfView);
    camera_->setUpVector(homeUp_);
    camera_->setPosition(homePosition_);
    camera_->setViewCenter(homeViewCentre_);
}

void Scene3DWidget::setHomeView(const QVector3D& position, const QVector3D& viewCentre,
                                const QVector3D& up) {
    homePosition_ = position;
    homeViewCentre_ = viewCentre;
    homeUp_ = up;
    resetView();
}

void Scene3DWidget::setClearColour(const QColor& colour) {
    const SceneChange change(*this);
    clearColour_ = colour;
    clearBuffers_->setClearColor(colour);
}

void Scene3DWidget::setCameraSpeeds(float linear, float look) {
    controller_->setSpeeds(linear, look);
}

void Scene3DWidget::setCameraControlEnabled(bool enabled) { controller_->setEnabled(enabled); }

void Scene3DWidget::setFieldOfView(float degrees) {
    const SceneChange change(*this);
    camera_->lens()->setFieldOfView(degrees);
}

void Scene3DWidget::chooseScreenshotFile() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the view"), QString(),
                                                      tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    status_->setText(saveScreenshot(path) ? tr("Saved %1").arg(path)
                                          : tr("Cannot save %1").arg(path));
    status_->show();
}

void Scene3DWidget::rayThrough(const QPointF& windowPoint, QVector3D& origin,
                               QVector3D& direction) const {
    const QMatrix4x4 inverse = (camera_->projectionMatrix() * camera_->viewMatrix()).inverted();
    const auto w = static_cast<float>(std::max(1, surface_->width()));
    const auto h = static_cast<float>(std::max(1, surface_->height()));
    const float x = 2.0f * static_cast<float>(windowPoint.x()) / w - 1.0f;
    const float y = 1.0f - 2.0f * static_cast<float>(windowPoint.y()) / h;
    const QVector3D nearPoint = inverse.map(QVector3D(x, y, -1.0f));
    const QVector3D farPoint = inverse.map(QVector3D(x, y, 1.0f));
    origin = nearPoint;
    direction = (farPoint - nearPoint).normalized();
}

void Scene3DWidget::sortTranslucentEntities() {
    const SceneChange change(*this);
    const auto entities = root_->findChildren<Qt3DCore::QEntity*>();
    for (Qt3DCore::QEntity* entity : entities) {
        const auto materials = entity->componentsOfType<UnlitMaterial>();
        const bool translucent = !materials.isEmpty() && materials.front()->translucent();
        if (translucent && !entity->components().contains(translucentLayer_))
            entity->addComponent(translucentLayer_);
    }
}

QImage Scene3DWidget::captureFrame(int timeoutMilliseconds) {
    if (!openGLIsAvailable()) return {};
    // A frame asked for now: one already being drawn may predate the latest change, so then
    // the one after it.
    const quint64 wanted = pendingSerial_ + 1;
    requestFrame();
    if (shownSerial_ < wanted) {
        QEventLoop loop;
        const auto connection = connect(this, &Scene3DWidget::frameShown, &loop, [&] {
            if (shownSerial_ >= wanted) loop.quit();
        });
        QTimer::singleShot(timeoutMilliseconds, &loop, &QEventLoop::quit);
        loop.exec();
        disconnect(connection);
    }
    if (shownSerial_ < wanted || surface_->frame().isNull()) return {};
    return surface_->frame().scaled(surface_->pixelSize(), Qt::IgnoreAspectRatio,
                                    Qt::FastTransformation);
}

bool Scene3DWidget::saveScreenshot(const QString& path, int timeoutMilliseconds) {
    const QImage frame = captureFrame(timeoutMilliseconds);
    return !frame.isNull() && frame.save(path, "PNG");
}

QPointF Scene3DWidget::projectToFrame(const QVector3D& world, const QSize& frameSize) const {
    const QMatrix4x4 viewProjection = camera_->projectionMatrix() * camera_->viewMatrix();
    const QVector3D ndc = viewProjection.map(world);  // divides by w
    return {(ndc.x() + 1.0) * 0.5 * frameSize.width(), (1.0 - ndc.y()) * 0.5 * frameSize.height()};
}

SceneChange::SceneChange(Scene3DWidget& view) : view_(view), lock_(view.sceneMutex()) {
    ++view_.changeDepth_;
}

SceneChange::SceneChange(Scene3DWidget& view, std::try_to_lock_t)
    : view_(view), lock_(view.sceneMutex(), std::try_to_lock) {
    if (owns()) ++view_.changeDepth_;
}

SceneChange::~SceneChange() {
    if (!owns()) return;
    if (--view_.changeDepth_ == 0) view_.sceneChanged();
}

}  // namespace leme::views
