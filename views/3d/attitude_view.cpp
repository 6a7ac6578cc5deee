#include "views/3d/attitude_view.h"

#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>

#include "views/3d/arrow_entity.h"
#include "views/3d/unlit_material.h"
#include "views/3d/vertex_mesh.h"

namespace leme::views {

const QColor AttitudeView::kSimulatedSunColour(255, 140, 0);
const QColor AttitudeView::kDeterminedSunColour(255, 105, 180);

namespace {

constexpr float kReferenceAxisLength = 2.6f;  // m
constexpr float kBodyAxisLength = 1.5f;       // m
constexpr float kSunArrowLength = 2.3f;       // m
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
    sortTranslucentEntities();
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
    makeCube(body_, body_layout::kPlatformSide, QVector3D(), QColor(165, 165, 175));
    makeCube(body_, body_layout::kPayloadSide, QVector3D(0.0f, 0.0f, body_layout::kPayloadCentreZ),
             QColor(205, 165, 70));
    for (int axis = 0; axis < 3; ++axis) {
        auto* arrow = new ArrowEntity(kAxisColours[static_cast<std::size_t>(axis)], 0.018f, body_);
        QVector3D direction;
        direction[axis] = 1.0f;
        arrow->setArrow(QVector3D(), direction, kBodyAxisLength);
    }
    for (std::size_t i = 0; i < kPanelCount; ++i) {
        panels_[i] = new SolarPanelEntity(body_);
        PanelPlacement placement;
        placement.side = i == 0 ? 1 : -1;  // SAG1 on +Y, SAG2 on -Y, as the baseline
        panels_[i]->setPlacement(placement);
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
    attitude_ = QQuaternion(static_cast<float>(w), static_cast<float>(x), static_cast<float>(y),
                            static_cast<float>(z))
                    .normalized();
    bodyTransform_->setRotation(attitude_);
    turnLabelsToCamera();
}

void AttitudeView::setSunDirection(const QVector3D& sunBody) {
    simulatedSun_->setArrow(QVector3D(), sunBody, kSunArrowLength);
    for (auto* sensor : sensors_) sensor->setSunDirection(sunBody);
}

void AttitudeView::setDeterminedSun(const QVector3D& sunBody) {
    determinedSun_->setArrow(QVector3D(), sunBody, kSunArrowLength);
}

void AttitudeView::setPanel(std::size_t index, double angle, double offset, double width,
                            double height, int side) {
    if (index >= kPanelCount) return;
    panels_[index]->setPlacement({.angle = angle,
                                  .offset = offset,
                                  .width = width,
                                  .height = height,
                                  .side = side < 0 ? -1 : 1});
}

const PanelPlacement& AttitudeView::panel(std::size_t index) const {
    return panels_[index]->placement();
}

void AttitudeView::setSensorShadowed(std::size_t index, bool shadowed) {
    if (index < kSensorCount) sensors_[index]->setShadowed(shadowed);
}

void AttitudeView::setSensorMask(std::size_t sensor, std::size_t mask, double azimuthMin,
                                 double azimuthMax, double elevationMin, double elevationMax,
                                 bool enabled) {
    if (sensor >= kSensorCount) return;
    sensors_[sensor]->setMask(mask, {.azimuthMin = azimuthMin,
                                     .azimuthMax = azimuthMax,
                                     .elevationMin = elevationMin,
                                     .elevationMax = elevationMax,
                                     .enabled = enabled});
}

void AttitudeView::turnLabelsToCamera() {
    // The labels live in the body frame; undo the attitude so they keep facing the viewer.
    const QVector3D forward = (camera()->position() - camera()->viewCenter()).normalized();
    const QQuaternion facing = QQuaternion::fromDirection(forward, camera()->upVector());
    const QQuaternion inBody = attitude_.conjugated() * facing;
    for (auto* sensor : sensors_) sensor->setLabelRotation(inBody);
}

}  // namespace leme::views
