#pragma once
// A lit arrow (cylinder shaft and cone head) from a point along a direction: the Sun vectors and
// the body axes, solid so that they stay visible where a one-pixel line would vanish.

#include <QColor>
#include <QVector3D>
#include <Qt3DCore/QEntity>

namespace Qt3DCore {
class QTransform;
}
namespace Qt3DExtras {
class QConeMesh;
class QCylinderMesh;
}  // namespace Qt3DExtras

namespace leme::views {

class ArrowEntity : public Qt3DCore::QEntity {
    Q_OBJECT
  public:
    ArrowEntity(const QColor& colour, float radius, Qt3DCore::QNode* parent = nullptr);

    // A zero direction hides the arrow.
    void setArrow(const QVector3D& origin, const QVector3D& direction, float length);
    QVector3D tip() const { return tip_; }

  private:
    float radius_;
    QVector3D tip_;
    Qt3DCore::QEntity* shaft_;
    Qt3DCore::QEntity* head_;
    Qt3DCore::QTransform* shaftTransform_;
    Qt3DCore::QTransform* headTransform_;
    Qt3DExtras::QCylinderMesh* shaftMesh_;
    Qt3DExtras::QConeMesh* headMesh_;
};

}  // namespace leme::views
