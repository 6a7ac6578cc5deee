#pragma once
// The attitude view (thesis Fig 6.8): the spacecraft at the centre with the reference (J2000)
// frame as thin RGB lines and the body frame as RGB arrows; the platform and payload cubes, the two
// solar array wings at their angle with their normals, the eight CSS with their planes, numbers
// and fixed masks; the simulated Sun (orange) and the determined Sun (pink) from the body centre,
// and from every sensor a Sun line, dashed grey when that sensor is shadowed.
// Fed by plain setters, so it needs nothing from the kernel; units metres and radians.

#include <QQuaternion>
#include <QVector3D>
#include <array>

#include "views/3d/scene_3d_widget.h"
#include "views/3d/solar_panel_entity.h"
#include "views/3d/spacecraft_body_layout.h"
#include "views/3d/sun_sensor_entity.h"

namespace Qt3DCore {
class QTransform;
}

namespace leme::views {

class ArrowEntity;

class AttitudeView : public Scene3DWidget {
    Q_OBJECT
  public:
    static constexpr std::size_t kSensorCount = body_layout::kSensorCount;
    static constexpr std::size_t kPanelCount = body_layout::kPanelCount;
    static const QColor kSimulatedSunColour;
    static const QColor kDeterminedSunColour;

    explicit AttitudeView(QWidget* parent = nullptr);

    // Body relative to J2000, x,y,z,w as SCDyn_Y_Attitude_J (v_J = q v_B q*).
    void setAttitude(double x, double y, double z, double w);
    // Direction to the Sun in the body frame (Sun_J2BF), any length; zero hides it.
    void setSunDirection(const QVector3D& sunBody);
    // The Sun direction the on-board software determined, body frame; zero hides it.
    void setDeterminedSun(const QVector3D& sunBody);
    // Wing `index` (0: SAG1, 1: SAG2), as the SAG_Y_Angle/Offset/Width/Height/Side outputs.
    void setPanel(std::size_t index, double angle, double offset, double width, double height,
                  int side);
    // CSS `index` (0: CSS1) shadowed by a panel or a mask (CSS_Y_Shadow).
    void setSensorShadowed(std::size_t index, bool shadowed);
    // Fixed mask `mask` (0 or 1) of CSS `sensor`: azimuth min, max, elevation min, max (rad).
    void setSensorMask(std::size_t sensor, std::size_t mask, double azimuthMin, double azimuthMax,
                       double elevationMin, double elevationMax, bool enabled);

    QQuaternion attitude() const { return attitude_; }
    QVector3D bodyToWorld(const QVector3D& body) const { return attitude_.rotatedVector(body); }
    const PanelPlacement& panel(std::size_t index) const;
    const SunSensorEntity& sensor(std::size_t index) const { return *sensors_[index]; }

  private:
    void buildReferenceAxes();
    void buildBody();
    void turnLabelsToCamera();

    QQuaternion attitude_;
    Qt3DCore::QEntity* body_;
    Qt3DCore::QTransform* bodyTransform_;
    std::array<SolarPanelEntity*, kPanelCount> panels_{};
    std::array<SunSensorEntity*, kSensorCount> sensors_{};
    ArrowEntity* simulatedSun_;
    ArrowEntity* determinedSun_;
};

}  // namespace leme::views
