#include "views/3d/scene_3d_widget.h"

#include <QAction>
#include <QEventLoop>
#include <QFileDialog>
#include <QLabel>
#include <QMatrix4x4>
#include <QSurfaceFormat>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <Qt3DCore/QEntity>
#include <Qt3DExtras/QOrbitCameraController>
#include <Qt3DExtras/Qt3DWindow>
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
#include <memory>

#include "views/3d/forward_effect.h"
#include "views/3d/opengl_renderer.h"
#include "views/3d/stretched_frame.h"
#include "views/3d/unlit_material.h"

namespace leme::views {

namespace {

// Qt 6.4 defaults to its RHI renderer, which wants Vulkan-style shaders with Qt's private uniform
// block layouts; our annotation shaders are plain GLSL 3.2, so ask for the OpenGL renderer unless
// the user chose one. Qt3DWindow reads this when it is constructed.
Qt3DExtras::Qt3DWindow* makeWindow() {
    if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    auto* window = new Qt3DExtras::Qt3DWindow;
    // Qt3DWindow asks for 4x multisampling. Mesa's software rasterizer (no GPU) pays for it on
    // every pixel of every frame, and Qt 6.4 renders on the GUI thread: there the edges stay
    // aliased so the GUI stays responsive. A GPU keeps the multisampling.
    if (openGLIsSoftware()) {
        QSurfaceFormat format = window->format();
        format.setSamples(0);
        window->setFormat(format);
    }
    return window;
}

Qt3DRender::QTechniqueFilter* makeForwardFilter(Qt3DRender::QFrameGraphNode* parent) {
    auto* techniques = new Qt3DRender::QTechniqueFilter(parent);
    techniques->addMatch(forwardFilterKey());
    return techniques;
}

Qt3DRender::QTexture2D* makeTargetTexture(Qt3DRender::QAbstractTexture::TextureFormat format) {
    auto* texture = new Qt3DRender::QTexture2D;
    texture->setFormat(format);
    texture->setGenerateMipMaps(false);
    // Nearest: each drawn pixel becomes a block of whole pixels, so a line keeps its exact
    // colour (UnlitMaterial draws it the window's width times the scale).
    texture->setMinificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    texture->setSize(64, 64);
    return texture;
}

}  // namespace

Scene3DWidget::Scene3DWidget(QWidget* parent)
    : QWidget(parent),
      window_(makeWindow()),
      root_(new Qt3DCore::QEntity),
      camera_(window_->camera()),
      controller_(new Qt3DExtras::QOrbitCameraController(root_)),
      clearBuffers_(nullptr),
      capture_(nullptr),
      translucentLayer_(new Qt3DRender::QLayer(root_)),
      stretchedLayer_(new Qt3DRender::QLayer(root_)),
      toolBar_(new QToolBar(this)),
      status_(new QLabel(this)) {
    // Our own frame graph instead of QForwardRenderer's: the forward pass for the opaque scene,
    // then the translucent layer sorted back to front (into the smaller target when drawn
    // scaled, then stretched over the window), then the capture of the finished window.
    auto* surface = new Qt3DRender::QRenderSurfaceSelector;
    surface->setSurface(window_);
    Qt3DRender::QFrameGraphNode* sceneParent = surface;
    renderScale_ = renderScale();
    scaled_ = renderScale_ < 1.0;
    if (scaled_) {
        auto* selector = new Qt3DRender::QRenderTargetSelector(surface);
        buildScaledTarget(selector);
        selector->setTarget(scaledTarget_);
        sceneParent = selector;
    }
    auto* viewport = new Qt3DRender::QViewport(sceneParent);
    auto* cameraSelector = new Qt3DRender::QCameraSelector(viewport);
    cameraSelector->setCamera(camera_);
    auto* techniques = makeForwardFilter(cameraSelector);
    clearBuffers_ = new Qt3DRender::QClearBuffers(techniques);
    clearBuffers_->setBuffers(Qt3DRender::QClearBuffers::ColorDepthBuffer);
    clearBuffers_->setClearColor(clearColour_);
    auto* opaque = new Qt3DRender::QLayerFilter(clearBuffers_);
    opaque->addLayer(translucentLayer_);
    opaque->addLayer(stretchedLayer_);
    opaque->setFilterMode(Qt3DRender::QLayerFilter::DiscardAnyMatchingLayers);
    auto* translucent = new Qt3DRender::QLayerFilter(techniques);
    translucent->addLayer(translucentLayer_);
    translucent->setFilterMode(Qt3DRender::QLayerFilter::AcceptAnyMatchingLayers);
    auto* sort = new Qt3DRender::QSortPolicy(translucent);
    sort->setSortTypes(
        QList<Qt3DRender::QSortPolicy::SortType>{Qt3DRender::QSortPolicy::BackToFront});
    if (scaled_) {
        auto* windowViewport = new Qt3DRender::QViewport(surface);
        auto* windowCamera = new Qt3DRender::QCameraSelector(windowViewport);
        windowCamera->setCamera(camera_);
        auto* stretched = new Qt3DRender::QLayerFilter(makeForwardFilter(windowCamera));
        stretched->addLayer(stretchedLayer_);
        new StretchedFrame(scaledColour_, stretchedLayer_, root_);
        connect(window_, &QWindow::widthChanged, this, &Scene3DWidget::fitScaledTarget);
        connect(window_, &QWindow::heightChanged, this, &Scene3DWidget::fitScaledTarget);
        fitScaledTarget();
    }
    // Its own last branch, so it reads the finished window.
    capture_ = new Qt3DRender::QRenderCapture(surface);
    new Qt3DRender::QNoDraw(capture_);
    window_->setActiveFrameGraph(surface);
    // Render when something changed, not continuously: without a GPU, Mesa renders in software
    // and a continuous 60 Hz redraw takes the CPU the simulation and the GUI thread need.
    window_->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);

    window_->setRootEntity(root_);
    camera_->lens()->setPerspectiveProjection(kDefaultFieldOfView, 4.0f / 3.0f, 0.05f, 1000.0f);
    controller_->setCamera(camera_);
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
    container_ = QWidget::createWindowContainer(window_, this);
    container_->setMinimumSize(160, 120);
    container_->setFocusPolicy(Qt::StrongFocus);
    layout->addWidget(container_, 1);
    layout->addWidget(status_);
}

Scene3DWidget::~Scene3DWidget() = default;

void Scene3DWidget::buildScaledTarget(Qt3DRender::QFrameGraphNode* owner) {
    scaledTarget_ = new Qt3DRender::QRenderTarget(owner);
    scaledColour_ = makeTargetTexture(Qt3DRender::QAbstractTexture::RGBA8_UNorm);
    scaledDepth_ = makeTargetTexture(Qt3DRender::QAbstractTexture::D24);
    auto* colour = new Qt3DRender::QRenderTargetOutput;
    colour->setAttachmentPoint(Qt3DRender::QRenderTargetOutput::Color0);
    colour->setTexture(scaledColour_);
    auto* depth = new Qt3DRender::QRenderTargetOutput;
    depth->setAttachmentPoint(Qt3DRender::QRenderTargetOutput::Depth);
    depth->setTexture(scaledDepth_);
    scaledTarget_->addOutput(colour);
    scaledTarget_->addOutput(depth);
}

void Scene3DWidget::fitScaledTarget() {
    const qreal ratio = window_->devicePixelRatio();
    const QSize pixels(std::max(1, int(std::lround(window_->width() * ratio))),
                       std::max(1, int(std::lround(window_->height() * ratio))));
    const QSize drawn(std::max(1, int(std::lround(pixels.width() * renderScale_))),
                      std::max(1, int(std::lround(pixels.height() * renderScale_))));
    scaledColour_->setSize(drawn.width(), drawn.height());
    scaledDepth_->setSize(drawn.width(), drawn.height());
}

void Scene3DWidget::resetView() {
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
    clearColour_ = colour;
    clearBuffers_->setClearColor(colour);
}

void Scene3DWidget::setCameraSpeeds(float linear, float look) {
    controller_->setLinearSpeed(linear);
    controller_->setLookSpeed(look);
}

void Scene3DWidget::setCameraControlEnabled(bool enabled) { controller_->setEnabled(enabled); }

void Scene3DWidget::setFieldOfView(float degrees) { camera_->lens()->setFieldOfView(degrees); }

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
    const auto w = static_cast<float>(std::max(1, window_->width()));
    const auto h = static_cast<float>(std::max(1, window_->height()));
    const float x = 2.0f * static_cast<float>(windowPoint.x()) / w - 1.0f;
    const float y = 1.0f - 2.0f * static_cast<float>(windowPoint.y()) / h;
    const QVector3D nearPoint = inverse.map(QVector3D(x, y, -1.0f));
    const QVector3D farPoint = inverse.map(QVector3D(x, y, 1.0f));
    origin = nearPoint;
    direction = (farPoint - nearPoint).normalized();
}

void Scene3DWidget::sortTranslucentEntities() {
    const auto entities = root_->findChildren<Qt3DCore::QEntity*>();
    for (Qt3DCore::QEntity* entity : entities) {
        const auto materials = entity->componentsOfType<UnlitMaterial>();
        const bool translucent = !materials.isEmpty() && materials.front()->translucent();
        if (translucent && !entity->components().contains(translucentLayer_))
            entity->addComponent(translucentLayer_);
    }
}

Qt3DRender::QRenderCaptureReply* Scene3DWidget::requestCapture() {
    return capture_->requestCapture();
}

QImage Scene3DWidget::captureFrame(int timeoutMilliseconds) {
    std::unique_ptr<Qt3DRender::QRenderCaptureReply> reply(requestCapture());
    if (!reply) return {};
    if (!reply->isComplete()) {
        QEventLoop loop;
        QTimer::singleShot(timeoutMilliseconds, &loop, &QEventLoop::quit);
        connect(reply.get(), &Qt3DRender::QRenderCaptureReply::completed, &loop, &QEventLoop::quit);
        loop.exec();
    }
    return reply->isComplete() ? reply->image() : QImage();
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

}  // namespace leme::views
