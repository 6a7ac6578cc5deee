#include "views/3d/vertex_mesh.h"

#include <QByteArray>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>

namespace leme::views {

namespace {

template <typename Vector>
QByteArray packed(const QList<Vector>& vectors) {
    // QVector3D and QVector4D are plain float tuples: copy them as the vertex buffer wants them.
    return {reinterpret_cast<const char*>(vectors.constData()),
            static_cast<qsizetype>(vectors.size() * qsizetype{sizeof(Vector)})};
}

}  // namespace

VertexMesh::VertexMesh(PrimitiveType type, Qt3DCore::QNode* parent)
    : Qt3DRender::QGeometryRenderer(parent) {
    auto* geometry = new Qt3DCore::QGeometry(this);
    positionBuffer_ = new Qt3DCore::QBuffer(geometry);
    positionAttribute_ = new Qt3DCore::QAttribute(
        positionBuffer_, Qt3DCore::QAttribute::defaultPositionAttributeName(),
        Qt3DCore::QAttribute::Float, 3, 0, 0, sizeof(QVector3D));
    positionAttribute_->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    geometry->addAttribute(positionAttribute_);
    setGeometry(geometry);
    setPrimitiveType(type);
    setVertexCount(0);
}

void VertexMesh::setPositions(const QList<QVector3D>& positions) {
    positions_ = positions;
    positionBuffer_->setData(packed(positions));
    positionAttribute_->setCount(static_cast<uint>(positions.size()));
    setVertexCount(static_cast<int>(positions.size()));
}

void VertexMesh::setColours(const QList<QVector4D>& colours) {
    if (colourBuffer_ == nullptr) {
        colourBuffer_ = new Qt3DCore::QBuffer(geometry());
        colourAttribute_ = new Qt3DCore::QAttribute(
            colourBuffer_, Qt3DCore::QAttribute::defaultColorAttributeName(),
            Qt3DCore::QAttribute::Float, 4, 0, 0, sizeof(QVector4D));
        colourAttribute_->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
        geometry()->addAttribute(colourAttribute_);
    }
    colourBuffer_->setData(packed(colours));
    colourAttribute_->setCount(static_cast<uint>(colours.size()));
}

}  // namespace leme::views
