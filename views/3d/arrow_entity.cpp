#include "views/3d/arrow_entity.h"

#include <QQuaternion>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QConeMesh>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <algorithm>

namespace leme::views {

namespace {

constexpr float kHeadRadiusRatio = 2.5f;
constexpr float kHeadLengthRatio = 7.0f;

}  // namespace

ArrowEntity::ArrowEntity(const QColor& colour, float radius, Qt3DCore::QNode* parent)
    : Qt3DCore::QEntity(parent),
      radius_(radius),
      shaft_(new Qt3DCore::QEntity(this)),
      head_(new Qt3DCore::QEntity(this)),
      shaftTransform_(new Qt3DCore::QTransform),
      headTransform_(new Qt3DCore::QTransform),
      shaftMesh_(new Qt3DExtras::QCylinderMesh),
      headMesh_(new Qt3DExtras::QConeMesh) {
    auto* material = new Qt3DExtras::QDiffuseSpecularMaterial(this);
    material->setAmbient(colour.darker(250));
    material->setDiffuse(colour);
    material->setSpecular(QColor(40, 40, 40));
    shaftMesh_->setRadius(radius);
    shaftMesh_->setSlices(16);
    shaft_->addComponent(shaftMesh_);
    shaft_->addComponent(shaftTransform_);
    shaft_->addComponent(material);
    headMesh_->setBottomRadius(radius * kHeadRadiusRatio);
    headMesh_->setTopRadius(0.0f);
    headMesh_->setHasBottomEndcap(true);
    headMesh_->setSlices(16);
    head_->addComponent(headMesh_);
    head_->addComponent(headTransform_);
    head_->addComponent(material);
}

void ArrowEntity::setArrow(const QVector3D& origin, const QVector3D& direction, float length) {
    if (direction.lengthSquared() <= 0.0f || length <= 0.0f) {
        setEnabled(false);
        return;
    }
    setEnabled(true);
    const QVector3D unit = direction.normalized();
    // Meshes are built along +Y.
    const QQuaternion rotation = QQuaternion::rotationTo(QVector3D(0.0f, 1.0f, 0.0f), unit);
    const float headLength = std::min(radius_ * kHeadLengthRatio, 0.5f * length);
    const float shaftLength = length - headLength;
    shaftMesh_->setLength(shaftLength);
    headMesh_->setLength(headLength);
    shaftTransform_->setRotation(rotation);
    shaftTransform_->setTranslation(origin + unit * (0.5f * shaftLength));
    headTransform_->setRotation(rotation);
    headTransform_->setTranslation(origin + unit * (shaftLength + 0.5f * headLength));
    tip_ = origin + unit * length;
}

}  // namespace leme::views
