#pragma once
// One coarse Sun sensor on the body: its plane (a disc across the boresight), its number, its two
// fixed shadow masks as translucent patches of the sky it cannot see, and the line from the sensor
// towards the Sun: solid gold when the Sun reaches the sensor, dashed grey when a panel or a mask
// shadows it.

#include <QColor>
#include <QQuaternion>
#include <QVector3D>
#include <Qt3DCore/QEntity>
#include <array>
#include <optional>

namespace Qt3DCore {
class QTransform;
}

namespace leme::views {

class UnlitMaterial;
class VertexMesh;

struct SensorMask {
    double azimuthMin = 0.0;  // rad; min > max wraps through 180 deg
    double azimuthMax = 0.0;
    double elevationMin = 0.0;  // rad from the sensor plane
    double elevationMax = 0.0;
    bool enabled = false;
    bool operator==(const SensorMask&) const = default;
};

class SunSensorEntity : public Qt3DCore::QEntity {
    Q_OBJECT
  public:
    static constexpr std::size_t kMaskCount = 2;
    static constexpr float kSunLineLength = 1.6f;  // m
    static const QColor kLitLineColour;
    static const QColor kShadowedLineColour;

    SunSensorEntity(int number, const QVector3D& position, const QVector3D& boresight,
                    const QVector3D& azimuthReference, Qt3DCore::QNode* parent = nullptr);

    void setSunDirection(const QVector3D& sunBody);
    void setShadowed(bool shadowed);
    bool shadowed() const { return shadowed_; }
    void setMask(std::size_t index, const SensorMask& mask);
    // The mask as last set (nothing before the first setMask).
    std::optional<SensorMask> mask(std::size_t index) const {
        return index < kMaskCount ? masks_[index] : std::nullopt;
    }
    // Rotation of the number label in the body frame (so it can face the camera).
    void setLabelRotation(const QQuaternion& rotation);

    QVector3D position() const { return position_; }
    QVector3D boresight() const { return boresight_; }
    // Direction of (azimuth, elevation) in the body frame, as the CSS model measures them.
    QVector3D skyDirection(double azimuth, double elevation) const;

  private:
    void rebuildSunLine();

    QVector3D position_;
    QVector3D boresight_;
    QVector3D azimuthAxis_;      // azimuth 0
    QVector3D quarterTurnAxis_;  // azimuth 90 deg: boresight x azimuth 0
    QVector3D sunDirection_{1.0f, 0.0f, 0.0f};
    bool shadowed_ = false;
    VertexMesh* sunLine_;
    UnlitMaterial* sunLineMaterial_;
    std::array<Qt3DCore::QEntity*, kMaskCount> maskEntities_{};
    std::array<VertexMesh*, kMaskCount> maskMeshes_{};
    std::array<std::optional<SensorMask>, kMaskCount> masks_{};  // as last drawn
    Qt3DCore::QTransform* labelTransform_;
};

}  // namespace leme::views
