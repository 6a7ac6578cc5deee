#include "views/3d/sun_sensor_entity.h"

#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DExtras/QExtrudedTextMesh>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "views/3d/unlit_material.h"
#include "views/3d/vertex_mesh.h"

namespace leme::views {

const QColor SunSensorEntity::kLitLineColour(255, 210, 0);
const QColor SunSensorEntity::kShadowedLineColour(140, 140, 150);

namespace {

constexpr float kDiscRadius = 0.07f;    // m
constexpr float kMaskRadius = 0.3f;     // m: the masks sit on a small sky dome around the sensor
constexpr float kLabelDistance = 0.2f;  // m along the boresight
constexpr float kLabelScale = 0.12f;
constexpr int kDashCount = 8;
constexpr int kMaskSteps = 12;
const QColor kSensorColour(200, 200, 205);
const QColor kMaskColour(240, 100, 40, 150);
const QColor kLabelColour(255, 255, 255);

QVector3D perpendicularPart(const QVector3D& vector, const QVector3D& axis) {
    QVector3D part = vector - QVector3D::dotProduct(vector, axis) * axis;
    if (part.lengthSquared() < 1e-12f) {
        // Any direction across the axis will do, as the model's unitOrthogonal does.
        part = std::abs(axis.x()) < 0.9f ? QVector3D::crossProduct(axis, QVector3D(1, 0, 0))
                                         : QVector3D::crossProduct(axis, QVector3D(0, 1, 0));
    }
    return part.normalized();
}

}  // namespace

SunSensorEntity::SunSensorEntity(int number, const QVector3D& position, const QVector3D& boresight,
                                 const QVector3D& azimuthReference, Qt3DCore::QNode* parent)
    : Qt3DCore::QEntity(parent),
      position_(position),
      boresight_(boresight.normalized()),
      azimuthAxis_(perpendicularPart(azimuthReference, boresight_)),
      quarterTurnAxis_(QVector3D::crossProduct(boresight_, azimuthAxis_)),
      sunLine_(new VertexMesh(Qt3DRender::QGeometryRenderer::Lines)),
      sunLineMaterial_(new UnlitMaterial(kLitLineColour)),
      labelTransform_(new Qt3DCore::QTransform) {
    // The sensor plane: a thin disc whose axis (mesh Y) is the boresight.
    auto* disc = new Qt3DCore::QEntity(this);
    auto* discMesh = new Qt3DExtras::QCylinderMesh;
    discMesh->setRadius(kDiscRadius);
    discMesh->setLength(0.012f);
    discMesh->setSlices(24);
    auto* discTransform = new Qt3DCore::QTransform;
    discTransform->setRotation(QQuaternion::rotationTo(QVector3D(0, 1, 0), boresight_));
    discTransform->setTranslation(position_ + 0.01f * boresight_);
    auto* discMaterial = new Qt3DExtras::QDiffuseSpecularMaterial;
    discMaterial->setAmbient(kSensorColour.darker(220));
    discMaterial->setDiffuse(kSensorColour);
    disc->addComponent(discMesh);
    disc->addComponent(discTransform);
    disc->addComponent(discMaterial);

    auto* label = new Qt3DCore::QEntity(this);
    auto* text = new Qt3DExtras::QExtrudedTextMesh;
    text->setText(QString::number(number));
    text->setDepth(0.05f);
    labelTransform_->setScale(kLabelScale);
    labelTransform_->setTranslation(position_ + kLabelDistance * boresight_);
    label->addComponent(text);
    label->addComponent(labelTransform_);
    label->addComponent(new UnlitMaterial(kLabelColour));

    auto* line = new Qt3DCore::QEntity(this);
    sunLineMaterial_->setLineWidth(2.0f);
    line->addComponent(sunLine_);
    line->addComponent(sunLineMaterial_);

    for (std::size_t i = 0; i < kMaskCount; ++i) {
        maskEntities_[i] = new Qt3DCore::QEntity(this);
        maskMeshes_[i] = new VertexMesh(Qt3DRender::QGeometryRenderer::Triangles);
        maskEntities_[i]->addComponent(maskMeshes_[i]);
        maskEntities_[i]->addComponent(new UnlitMaterial(kMaskColour));
        maskEntities_[i]->setEnabled(false);
    }
    rebuildSunLine();
}

QVector3D SunSensorEntity::skyDirection(double azimuth, double elevation) const {
    const auto cosElevation = static_cast<float>(std::cos(elevation));
    return cosElevation * (static_cast<float>(std::cos(azimuth)) * azimuthAxis_ +
                           static_cast<float>(std::sin(azimuth)) * quarterTurnAxis_) +
           static_cast<float>(std::sin(elevation)) * boresight_;
}

void SunSensorEntity::setSunDirection(const QVector3D& sunBody) {
    sunDirection_ = sunBody;
    rebuildSunLine();
}

void SunSensorEntity::setShadowed(bool shadowed) {
    if (shadowed == shadowed_) return;
    shadowed_ = shadowed;
    rebuildSunLine();
}

void SunSensorEntity::rebuildSunLine() {
    sunLineMaterial_->setColour(shadowed_ ? kShadowedLineColour : kLitLineColour);
    QList<QVector3D> segments;
    if (sunDirection_.lengthSquared() > 0.0f) {
        const QVector3D step = sunDirection_.normalized() * (kSunLineLength / kDashCount);
        if (shadowed_) {
            // Dashes: every other piece of the line.
            for (int dash = 0; dash < kDashCount; dash += 2) {
                segments << position_ + static_cast<float>(dash) * step
                         << position_ + static_cast<float>(dash + 1) * step;
            }
        } else {
            segments << position_ << position_ + static_cast<float>(kDashCount) * step;
        }
    }
    sunLine_->setPositions(segments);
}

void SunSensorEntity::setMask(std::size_t index, const SensorMask& mask) {
    if (index >= kMaskCount) return;
    if (masks_[index] == mask) return;  // fed at 10 Hz; rebuilt only when it changes
    masks_[index] = mask;
    double azimuthMin = mask.azimuthMin;
    double azimuthMax = mask.azimuthMax;
    if (azimuthMin > azimuthMax) azimuthMax += 2.0 * std::numbers::pi;  // wraps through 180 deg
    // Below the sensor plane the sensor sees nothing anyway.
    const double elevationMin = std::clamp(mask.elevationMin, 0.0, std::numbers::pi / 2);
    const double elevationMax = std::clamp(mask.elevationMax, 0.0, std::numbers::pi / 2);
    const bool visible = mask.enabled && azimuthMax > azimuthMin && elevationMax > elevationMin;
    maskEntities_[index]->setEnabled(visible);
    if (!visible) return;
    QList<QVector3D> triangles;
    const double azimuthStep = (azimuthMax - azimuthMin) / kMaskSteps;
    const double elevationStep = (elevationMax - elevationMin) / kMaskSteps;
    const auto corner = [&](int a, int e) {
        return position_ + kMaskRadius * skyDirection(azimuthMin + a * azimuthStep,
                                                      elevationMin + e * elevationStep);
    };
    for (int a = 0; a < kMaskSteps; ++a) {
        for (int e = 0; e < kMaskSteps; ++e) {
            triangles << corner(a, e) << corner(a + 1, e) << corner(a + 1, e + 1);
            triangles << corner(a, e) << corner(a + 1, e + 1) << corner(a, e + 1);
        }
    }
    maskMeshes_[index]->setPositions(triangles);
}

void SunSensorEntity::setLabelRotation(const QQuaternion& rotation) {
    labelTransform_->setRotation(rotation);
}

}  // namespace leme::views
