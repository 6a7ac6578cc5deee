#pragma once
// A geometry renderer whose vertices are replaced wholesale from the GUI thread: line sets,
// line strips and triangle lists that follow the simulation (Sun lines, orbit, masks, layers).

#include <QList>
#include <QVector3D>
#include <QVector4D>
#include <Qt3DRender/QGeometryRenderer>

namespace Qt3DCore {
class QAttribute;
class QBuffer;
}  // namespace Qt3DCore

namespace leme::views {

class VertexMesh : public Qt3DRender::QGeometryRenderer {
    Q_OBJECT
  public:
    explicit VertexMesh(PrimitiveType type, Qt3DCore::QNode* parent = nullptr);

    void setPositions(const QList<QVector3D>& positions);
    // One RGBA colour per vertex, for UnlitMaterial::Colouring::PerVertex; same count as the
    // positions.
    void setColours(const QList<QVector4D>& colours);
    const QList<QVector3D>& positions() const { return positions_; }

  private:
    QList<QVector3D> positions_;
    Qt3DCore::QBuffer* positionBuffer_;
    Qt3DCore::QAttribute* positionAttribute_;
    Qt3DCore::QBuffer* colourBuffer_ = nullptr;
    Qt3DCore::QAttribute* colourAttribute_ = nullptr;
};

}  // namespace leme::views
