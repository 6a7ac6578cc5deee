#include "views/3d/solar_panel_entity.h"

#include <QQuaternion>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <cmath>
#include <numbers>

#include "views/3d/arrow_entity.h"

namespace leme::views {

namespace {

constexpr float kPlateThickness = 0.02f;  // m, only so the plate has two visible faces
constexpr float kNormalLength = 0.6f;     // m
const QColor kPanelColour(40, 70, 190);
const QColor kNormalColour(0, 220, 230);

}  // namespace

QVector3D PanelPlacement::normal() const {
    return {static_cast<float>(std::cos(angle)), 0.0f, static_cast<float>(-std::sin(angle))};
}

QVector3D PanelPlacement::heightAxis() const {
    return {static_cast<float>(std::sin(angle)), 0.0f, static_cast<float>(std::cos(angle))};
}

QVector3D PanelPlacement::centre() const {
    return {0.0f, static_cast<float>(side * (offset + 0.5 * width)), 0.0f};
}

SolarPanelEntity::SolarPanelEntity(Qt3DCore::QNode* parent)
    : Qt3DCore::QEntity(parent),
      plate_(new Qt3DExtras::QCuboidMesh),
      plateTransform_(new Qt3DCore::QTransform),
      normalArrow_(new ArrowEntity(kNormalColour, 0.012f, this)) {
    auto* plate = new Qt3DCore::QEntity(this);
    auto* material = new Qt3DExtras::QDiffuseSpecularMaterial(plate);
    material->setAmbient(kPanelColour.darker(200));
    material->setDiffuse(kPanelColour);
    material->setSpecular(QColor(25, 25, 35));  // faint: seen along the light it must stay blue
    material->setShininess(40.0f);
    plate->addComponent(plate_);
    plate->addComponent(plateTransform_);
    plate->addComponent(material);
    setPlacement(placement_);
}

void SolarPanelEntity::setPlacement(const PanelPlacement& placement) {
    placement_ = placement;
    // The plate's local X is the wing normal, Y the body Y, Z the height direction: Ry(angle).
    plate_->setXExtent(kPlateThickness);
    plate_->setYExtent(static_cast<float>(placement.width));
    plate_->setZExtent(static_cast<float>(placement.height));
    const auto degrees = static_cast<float>(placement.angle * 180.0 / std::numbers::pi);
    plateTransform_->setRotation(QQuaternion::fromAxisAndAngle(0.0f, 1.0f, 0.0f, degrees));
    plateTransform_->setTranslation(placement.centre());
    normalArrow_->setArrow(placement.centre(), placement.normal(), kNormalLength);
}

}  // namespace leme::views
