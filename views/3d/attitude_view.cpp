#include "views/3d/attitude_view.h"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QThreadPool>
#include <QToolBar>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>

#include "views/3d/arrow_entity.h"
#include "views/3d/scene_change.h"
#include "views/3d/triangle_mesh.h"
#include "views/3d/unlit_material.h"
#include "views/3d/vertex_mesh.h"

namespace leme::views {

const QColor AttitudeView::kSimulatedSunColour(255, 140, 0);
const QColor AttitudeView::kDeterminedSunColour(255, 105, 180);

namespace {

// Meshes load on a thread of their own, never on QThreadPool::globalInstance(): Qt's painting
// splits a large image conversion or scaling into tasks on that pool and waits for them, so a
// paint would wait behind a load (leme-soak: 80-100 ms paints while the global pool's two
// threads deleted folders).
struct MeshLoadingPool : QThreadPool {
    MeshLoadingPool() { setMaxThreadCount(1); }  // one load at a time
};

QThreadPool& meshLoading() {
    static MeshLoadingPool pool;
    return pool;
}

constexpr float kReferenceAxisLength = 2.6f;  // m
constexpr float kBodyAxisLength = 1.5f;       // m
constexpr float kSunArrowLength = 2.3f;       // m
constexpr float kSunCameraDistance = 7.0f;    // m, the camera "at the Sun" looks from here
constexpr float kSensorFieldOfView = 90.0f;   // deg: a wide sky, as a sensor sees it
const QColor kMeshColour(175, 175, 185);
const std::array<QColor, 3> kAxisColours{QColor(230, 40, 40), QColor(40, 200, 60),
                                         QColor(60, 110, 255)};

Qt3DCore::QEntity* makeCube(Qt3DCore::QEntity* parent, float side, const QVector3D& centre,
                            const QColor& colour) {
    auto* cube = new Qt3DCore::QEntity(parent);
    auto* mesh = new Qt3DExtras::QCuboidMesh;
    mesh->setXExtent(side);
    mesh->setYExtent(side);
    mesh->setZExtent(side);
    auto* transform = new Qt3DCore::QTransform;
    transform->setTranslation(centre);
    auto* material = new Qt3DExtras::QDiffuseSpecularMaterial;
    material->setAmbient(colour.darker(230));
    material->setDiffuse(colour);
    material->setSpecular(QColor(30, 30, 30));
    cube->addComponent(mesh);
    cube->addComponent(transform);
    cube->addComponent(material);
    return cube;
}

void addLight(Qt3DCore::QEntity* parent, const QVector3D& direction, float intensity) {
    auto* entity = new Qt3DCore::QEntity(parent);
    auto* light = new Qt3DRender::QDirectionalLight;
    light->setWorldDirection(direction);
    light->setIntensity(intensity);
    entity->addComponent(light);
}

}  // namespace

AttitudeView::AttitudeView(QWidget* parent)
    : Scene3DWidget(parent),
      body_(new Qt3DCore::QEntity(sceneRoot())),
      bodyTransform_(new Qt3DCore::QTransform),
      simulatedSun_(nullptr),
      determinedSun_(nullptr) {
    // A key light from behind the default camera and a weaker fill, so every face reads.
    addLight(sceneRoot(), QVector3D(-0.5f, -0.3f, -0.8f), 0.9f);
    addLight(sceneRoot(), QVector3D(0.6f, 0.5f, 0.3f), 0.35f);
    buildReferenceAxes();
    body_->addComponent(bodyTransform_);
    buildBody();
    setHomeView(QVector3D(5.2f, 3.6f, 3.0f), QVector3D(0.0f, 0.0f, 0.2f),
                QVector3D(0.0f, 0.0f, 1.0f));
    setCameraSpeeds(8.0f, 180.0f);
    connect(camera(), &Qt3DRender::QCamera::viewMatrixChanged, this,
            &AttitudeView::turnLabelsToCamera);
    setSunDirection(QVector3D(1.0f, 0.0f, 0.0f));
    setDeterminedSun(QVector3D());
    turnLabelsToCamera();
    editor_ = new PanelEditor(this, body_);
    connect(editor_, &PanelEditor::dragged, this, &AttitudeView::showDragged);
    connect(editor_, &PanelEditor::edited, this,
            [this](std::size_t panel, PanelEditor::Dimension dimension, double value) {
                showDragged(panel, dimension, value);
                Q_EMIT panelEdited(panel, dimension, value);
            });
    connect(&meshWatcher_, &QFutureWatcher<MeshData>::finished, this, [this] {
        const bool ok = setBodyMesh(meshWatcher_.result());
        Q_EMIT bodyMeshLoaded(ok, bodyMeshError_);
    });
    // Mouse input of the surface reaches the editor first; the camera gets what it leaves.
    surfaceWidget()->installEventFilter(this);
    buildToolBar();
    sortTranslucentEntities();
}

void AttitudeView::buildToolBar() {
    auto* cameras = new QComboBox(this);
    cameras->setToolTip(tr("Where the camera looks from"));
    cameras->addItem(tr("Free camera"));
    cameras->addItem(tr("From the Sun"));
    for (std::size_t i = 0; i < kSensorCount; ++i) cameras->addItem(tr("From CSS%1").arg(i + 1));
    connect(cameras, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index <= 0)
            setCameraMode(CameraMode::Free);
        else if (index == 1)
            setCameraMode(CameraMode::Sun);
        else
            setCameraMode(CameraMode::Sensor, static_cast<std::size_t>(index - 2));
    });
    toolBar()->addWidget(cameras);
    toolBar()->addSeparator();
    QAction* edit = toolBar()->addAction(tr("Edit panels"));
    edit->setObjectName(QStringLiteral("EditPanelsAction"));
    edit->setCheckable(true);
    edit->setToolTip(tr("Drag the green handles to change the wings' offset, width and height"));
    connect(edit, &QAction::toggled, this, &AttitudeView::setEditMode);
    auto* step = new QDoubleSpinBox(this);
    step->setObjectName(QStringLiteral("GridStep"));
    step->setToolTip(tr("Grid step the handles snap to"));
    step->setDecimals(3);
    step->setRange(0.001, 1.0);
    step->setSingleStep(0.01);
    step->setValue(editor_->gridStep());
    step->setSuffix(tr(" m"));
    connect(step, &QDoubleSpinBox::valueChanged, editor_, &PanelEditor::setGridStep);
    toolBar()->addWidget(step);
    toolBar()->addSeparator();
    toolBar()->addAction(tr("Body mesh…"), this, [this] {
        QDialog dialog(this);
        dialog.setWindowTitle(tr("Body mesh"));
        auto* form = new QFormLayout(&dialog);
        auto* path = new QLineEdit(&dialog);
        auto* browse = new QPushButton(tr("Browse…"), &dialog);
        connect(browse, &QPushButton::clicked, &dialog, [&dialog, path] {
            const QString file = QFileDialog::getOpenFileName(
                &dialog, tr("Body mesh"), QString(),
                tr("Meshes (*.gltf *.glb *.obj *.stl);;All files (*)"));
            if (!file.isEmpty()) path->setText(file);
        });
        auto* row = new QHBoxLayout;
        row->addWidget(path, 1);
        row->addWidget(browse);
        form->addRow(tr("File (empty: the cubes)"), row);
        auto* scale = new QDoubleSpinBox(&dialog);
        scale->setDecimals(4);
        scale->setRange(0.0001, 1000.0);
        scale->setValue(1.0);
        form->addRow(tr("Scale"), scale);
        std::array<QDoubleSpinBox*, 3> offset{};
        auto* offsets = new QHBoxLayout;
        for (auto*& axis : offset) {
            axis = new QDoubleSpinBox(&dialog);
            axis->setRange(-100.0, 100.0);
            axis->setDecimals(3);
            axis->setSuffix(tr(" m"));
            offsets->addWidget(axis);
        }
        form->addRow(tr("Offset (x, y, z)"), offsets);
        auto* buttons =
            new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
        connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
        connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
        form->addRow(buttons);
        if (dialog.exec() != QDialog::Accepted) return;
        loadBodyMesh(path->text().trimmed(), static_cast<float>(scale->value()),
                     QVector3D(static_cast<float>(offset[0]->value()),
                               static_cast<float>(offset[1]->value()),
                               static_cast<float>(offset[2]->value())));
    });
    connect(this, &AttitudeView::bodyMeshLoaded, this, [this](bool ok, const QString& message) {
        statusLabel()->setText(ok ? tr("Body mesh shown") : message);
        statusLabel()->show();
    });
}

void AttitudeView::setCameraMode(CameraMode mode, std::size_t sensor) {
    const SceneChange change(*this);
    cameraMode_ = mode;
    cameraSensor_ = std::min(sensor, kSensorCount - 1);
    setCameraControlEnabled(mode == CameraMode::Free);
    if (mode == CameraMode::Free)
        resetView();
    else
        followCamera();
}

void AttitudeView::followCamera() {
    if (cameraMode_ == CameraMode::Free) return;
    const QVector3D sun =
        sunBody_.lengthSquared() > 0.0f ? sunBody_.normalized() : QVector3D(1.0f, 0.0f, 0.0f);
    QVector3D position, centre;
    if (cameraMode_ == CameraMode::Sun) {
        position = kSunCameraDistance * sun;
        centre = QVector3D();
        setFieldOfView(kDefaultFieldOfView);
    } else {
        // Just off the sensor's plane, looking along its Sun line: what blocks it is in front.
        const SunSensorEntity& css = *sensors_[cameraSensor_];
        position = css.position() + 0.08f * css.boresight();
        centre = position + sun;
        setFieldOfView(kSensorFieldOfView);
    }
    position = bodyToWorld(position);
    centre = bodyToWorld(centre);
    const QVector3D forward = (centre - position).normalized();
    QVector3D up(0.0f, 0.0f, 1.0f);
    if (std::abs(QVector3D::dotProduct(up, forward)) > 0.95f) up = QVector3D(1.0f, 0.0f, 0.0f);
    camera()->setUpVector(up);
    camera()->setPosition(position);
    camera()->setViewCenter(centre);
}

void AttitudeView::loadBodyMesh(const QString& path, float scale, const QVector3D& offset) {
    if (path.isEmpty()) {
        meshWatcher_.setFuture(QFuture<MeshData>());  // a load still running is dropped
        setBodyMesh(MeshData{});
        return;
    }
    meshWatcher_.setFuture(QtConcurrent::run(
        &meshLoading(), [path, scale, offset] { return MeshLoader::load(path, scale, offset); }));
}

bool AttitudeView::setBodyMesh(const MeshData& mesh) {
    const SceneChange change(*this);
    bodyMeshError_ = mesh.error;
    if (!mesh.ok() && !mesh.error.isEmpty()) return false;  // a refused file keeps what is shown
    if (bodyMesh_ != nullptr) {
        delete bodyMesh_;  // now, with the scene held (a deleteLater would run outside it)
        bodyMesh_ = nullptr;
    }
    const bool shown = mesh.ok();
    for (auto* cube : cubes_) cube->setEnabled(!shown);
    if (!shown) return true;
    bodyMesh_ = new Qt3DCore::QEntity(body_);
    auto* material = new Qt3DExtras::QDiffuseSpecularMaterial;
    material->setAmbient(kMeshColour.darker(230));
    material->setDiffuse(kMeshColour);
    material->setSpecular(QColor(30, 30, 30));
    bodyMesh_->addComponent(new TriangleMesh(mesh));
    bodyMesh_->addComponent(material);
    return true;
}

void AttitudeView::setEditMode(bool on) {
    const SceneChange change(*this);
    editor_->setEnabled(on);
    if (auto* action = toolBar()->findChild<QAction*>(QStringLiteral("EditPanelsAction")))
        action->setChecked(on);
    statusLabel()->setText(
        on ? tr("Edit mode: drag a green handle; it snaps to %1 m").arg(editor_->gridStep())
           : QString());
    statusLabel()->setVisible(on);
}

void AttitudeView::showDragged(std::size_t panel, PanelEditor::Dimension dimension, double value) {
    statusLabel()->setText(tr("SAG%1 %2: %3 m")
                               .arg(panel + 1)
                               .arg(PanelEditor::dimensionName(dimension))
                               .arg(value, 0, 'f', 3));
    statusLabel()->show();
}

bool AttitudeView::eventFilter(QObject* watched, QEvent* event) {
    if (watched != surfaceWidget() || !editor_->enabled())
        return Scene3DWidget::eventFilter(watched, event);
    auto* mouse = dynamic_cast<QMouseEvent*>(event);
    if (mouse == nullptr) return false;
    const SceneChange change(*this);  // the handles and the wing follow the drag
    switch (event->type()) {
        case QEvent::MouseButtonPress:
            if (mouse->button() == Qt::LeftButton && editor_->press(mouse->position())) {
                setCameraControlEnabled(false);
                return true;
            }
            return false;
        case QEvent::MouseMove:
            return editor_->move(mouse->position());
        case QEvent::MouseButtonRelease:
            if (mouse->button() == Qt::LeftButton && editor_->release(mouse->position())) {
                setCameraControlEnabled(cameraMode_ == CameraMode::Free);
                return true;
            }
            return false;
        default:
            return false;
    }
}

void AttitudeView::buildReferenceAxes() {
    for (int axis = 0; axis < 3; ++axis) {
        QVector3D tip;
        tip[axis] = kReferenceAxisLength;
        auto* entity = new Qt3DCore::QEntity(sceneRoot());
        auto* line = new VertexMesh(Qt3DRender::QGeometryRenderer::Lines);
        line->setPositions({QVector3D(), tip});
        auto* material = new UnlitMaterial(kAxisColours[static_cast<std::size_t>(axis)]);
        material->setLineWidth(1.5f);
        entity->addComponent(line);
        entity->addComponent(material);
    }
}

void AttitudeView::buildBody() {
    cubes_[0] = makeCube(body_, body_layout::kPlatformSide, QVector3D(), QColor(165, 165, 175));
    cubes_[1] = makeCube(body_, body_layout::kPayloadSide,
                         QVector3D(0.0f, 0.0f, body_layout::kPayloadCentreZ), QColor(205, 165, 70));
    for (int axis = 0; axis < 3; ++axis) {
        auto* arrow = new ArrowEntity(kAxisColours[static_cast<std::size_t>(axis)], 0.018f, body_);
        QVector3D direction;
        direction[axis] = 1.0f;
        arrow->setArrow(QVector3D(), direction, kBodyAxisLength);
    }
    for (std::size_t i = 0; i < kPanelCount; ++i) {
        panels_[i] = new SolarPanelEntity(body_);
        fed_[i].side = i == 0 ? 1 : -1;  // SAG1 on +Y, SAG2 on -Y, as the baseline
        panels_[i]->setPlacement(fed_[i]);
    }
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        sensors_[i] = new SunSensorEntity(static_cast<int>(i + 1), body_layout::sensorPosition(i),
                                          body_layout::sensorBoresight(i),
                                          body_layout::sensorAzimuthReference(i), body_);
    }
    simulatedSun_ = new ArrowEntity(kSimulatedSunColour, 0.03f, body_);
    determinedSun_ = new ArrowEntity(kDeterminedSunColour, 0.025f, body_);
}

void AttitudeView::setAttitude(double x, double y, double z, double w) {
    const SceneChange change(*this);
    attitude_ = QQuaternion(static_cast<float>(w), static_cast<float>(x), static_cast<float>(y),
                            static_cast<float>(z))
                    .normalized();
    bodyTransform_->setRotation(attitude_);
    turnLabelsToCamera();
    followCamera();
}

void AttitudeView::setSunDirection(const QVector3D& sunBody) {
    const SceneChange change(*this);
    sunBody_ = sunBody;
    simulatedSun_->setArrow(QVector3D(), sunBody, kSunArrowLength);
    for (auto* sensor : sensors_) sensor->setSunDirection(sunBody);
    followCamera();
}

void AttitudeView::setDeterminedSun(const QVector3D& sunBody) {
    const SceneChange change(*this);
    determinedSun_->setArrow(QVector3D(), sunBody, kSunArrowLength);
}

void AttitudeView::setPanel(std::size_t index, double angle, double offset, double width,
                            double height, int side) {
    const SceneChange change(*this);
    if (index >= kPanelCount) return;
    fed_[index] = {.angle = angle,
                   .offset = offset,
                   .width = width,
                   .height = height,
                   .side = side < 0 ? -1 : 1};
    auto& preview = previews_[index];
    if (preview && !(editor_->dragging())) {
        const double fedValue = preview->dimension == PanelEditor::Dimension::Offset  ? offset
                                : preview->dimension == PanelEditor::Dimension::Width ? width
                                                                                      : height;
        if (fedValue != preview->fedValue) preview.reset();  // the model took (or undid) it
    }
    if (preview) {
        // The preview keeps its edited dimension; the rest (the angle) follows the frames.
        PanelPlacement shown = fed_[index];
        switch (preview->dimension) {
            case PanelEditor::Dimension::Offset:
                shown.offset = preview->placement.offset;
                break;
            case PanelEditor::Dimension::Width:
                shown.width = preview->placement.width;
                break;
            case PanelEditor::Dimension::Height:
                shown.height = preview->placement.height;
                break;
        }
        preview->placement = shown;
    }
    applyPanel(index);
}

void AttitudeView::previewPanel(std::size_t index, const PanelPlacement& placement) {
    const SceneChange change(*this);
    if (index >= kPanelCount) return;
    const PanelPlacement& fed = fed_[index];
    // Which dimension differs from the fed wing is the one being edited.
    PanelEditor::Dimension dimension = PanelEditor::Dimension::Height;
    double fedValue = fed.height;
    if (placement.offset != fed.offset) {
        dimension = PanelEditor::Dimension::Offset;
        fedValue = fed.offset;
    } else if (placement.width != fed.width) {
        dimension = PanelEditor::Dimension::Width;
        fedValue = fed.width;
    }
    previews_[index] = Preview{placement, dimension, fedValue};
    applyPanel(index);
}

void AttitudeView::clearPanelPreview(std::size_t index) {
    const SceneChange change(*this);
    if (index >= kPanelCount) return;
    previews_[index].reset();
    applyPanel(index);
}

void AttitudeView::applyPanel(std::size_t index) {
    panels_[index]->setPlacement(previews_[index] ? previews_[index]->placement : fed_[index]);
    if (editor_) editor_->placeHandles();
}

const PanelPlacement& AttitudeView::panel(std::size_t index) const {
    return panels_[index]->placement();
}

void AttitudeView::setSensorShadowed(std::size_t index, bool shadowed) {
    const SceneChange change(*this);
    if (index < kSensorCount) sensors_[index]->setShadowed(shadowed);
}

void AttitudeView::setSensorMask(std::size_t sensor, std::size_t mask, double azimuthMin,
                                 double azimuthMax, double elevationMin, double elevationMax,
                                 bool enabled) {
    const SceneChange change(*this);
    if (sensor >= kSensorCount) return;
    sensors_[sensor]->setMask(mask, {.azimuthMin = azimuthMin,
                                     .azimuthMax = azimuthMax,
                                     .elevationMin = elevationMin,
                                     .elevationMax = elevationMax,
                                     .enabled = enabled});
}

void AttitudeView::turnLabelsToCamera() {
    const SceneChange change(*this);
    // The labels live in the body frame; undo the attitude so they keep facing the viewer.
    const QVector3D forward = (camera()->position() - camera()->viewCenter()).normalized();
    const QQuaternion facing = QQuaternion::fromDirection(forward, camera()->upVector());
    const QQuaternion inBody = attitude_.conjugated() * facing;
    for (auto* sensor : sensors_) sensor->setLabelRotation(inBody);
}

}  // namespace leme::views
