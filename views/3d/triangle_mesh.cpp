#include "views/3d/triangle_mesh.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>

namespace leme::views {

namespace {

constexpr uint kStride = 6 * sizeof(float);  // interleaved position and normal

}  // namespace

TriangleMesh::TriangleMesh(const MeshData& data, Qt3DCore::QNode* parent)
    : Qt3DRender::QGeometryRenderer(parent) {
    auto* geometry = new Qt3DCore::QGeometry(this);
    buffer_ = new Qt3DCore::QBuffer(geometry);
    position_ =
        new Qt3DCore::QAttribute(buffer_, Qt3DCore::QAttribute::defaultPositionAttributeName(),
                                 Qt3DCore::QAttribute::Float, 3, 0, 0, kStride);
    normal_ =
        new Qt3DCore::QAttribute(buffer_, Qt3DCore::QAttribute::defaultNormalAttributeName(),
                                 Qt3DCore::QAttribute::Float, 3, 0, 3 * sizeof(float), kStride);
    position_->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    normal_->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    geometry->addAttribute(position_);
    geometry->addAttribute(normal_);
    setGeometry(geometry);
    setPrimitiveType(Triangles);
    setData(data);
}

void TriangleMesh::setData(const MeshData& data) {
    QByteArray bytes;
    bytes.resize(data.positions.size() * qsizetype{kStride});
    auto* out = reinterpret_cast<float*>(bytes.data());
    for (qsizetype i = 0; i < data.positions.size(); ++i) {
        const QVector3D& p = data.positions[i];
        const QVector3D n = i < data.normals.size() ? data.normals[i] : QVector3D();
        *out++ = p.x();
        *out++ = p.y();
        *out++ = p.z();
        *out++ = n.x();
        *out++ = n.y();
        *out++ = n.z();
    }
    buffer_->setData(bytes);
    const auto count = static_cast<uint>(data.positions.size());
    position_->setCount(count);
    normal_->setCount(count);
    setVertexCount(static_cast<int>(count));
}

}  // namespace leme::views
