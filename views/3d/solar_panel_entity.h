#pragma once
// One solar array wing: a thin plate turning about body Y with its normal drawn as an arrow.
// Geometry as in models/illumination/solar_panel_geometry.h: at angle a the normal is
// (cos a, 0, -sin a), the height direction (sin a, 0, cos a); the wing spans side*[offset,
// offset + width] along Y and [-height/2, height/2] along the height direction.

#include <QVector3D>
#include <Qt3DCore/QEntity>

namespace Qt3DCore {
class QTransform;
}
namespace Qt3DExtras {
class QCuboidMesh;
}

namespace leme::views {

class ArrowEntity;

struct PanelPlacement {
    double angle = 0.0;   // rad, about body +Y
    double offset = 0.7;  // m, body centre to inner edge
    double width = 1.0;   // m, along Y
    double height = 1.5;  // m, across Y in the wing plane
    int side = 1;         // +1 on +Y, -1 on -Y

    QVector3D normal() const;
    QVector3D heightAxis() const;
    QVector3D centre() const;
};

class SolarPanelEntity : public Qt3DCore::QEntity {
    Q_OBJECT
  public:
    explicit SolarPanelEntity(Qt3DCore::QNode* parent = nullptr);

    void setPlacement(const PanelPlacement& placement);
    const PanelPlacement& placement() const { return placement_; }

  private:
    PanelPlacement placement_;
    Qt3DExtras::QCuboidMesh* plate_;
    Qt3DCore::QTransform* plateTransform_;
    ArrowEntity* normalArrow_;
};

}  // namespace leme::views
