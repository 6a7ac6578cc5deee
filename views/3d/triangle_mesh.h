#pragma once
// A lit triangle list (positions and normals): the geometry Qt 3D's Phong materials
// (QDiffuseSpecularMaterial) expect, for meshes read by MeshLoader and for the orbit tube; its
// vertices are replaced wholesale from the GUI thread.

#include <Qt3DRender/QGeometryRenderer>

#include "views/3d/mesh_loader.h"

namespace Qt3DCore {
class QAttribute;
class QBuffer;
}  // namespace Qt3DCore

namespace leme::views {

class TriangleMesh : public Qt3DRender::QGeometryRenderer {
    Q_OBJECT
  public:
    explicit TriangleMesh(const MeshData& data = {}, Qt3DCore::QNode* parent = nullptr);
    void setData(const MeshData& data);
    int triangleCount() const { return vertexCount() / 3; }

  private:
    Qt3DCore::QBuffer* buffer_;
    Qt3DCore::QAttribute* position_;
    Qt3DCore::QAttribute* normal_;
};

}  // namespace leme::views
