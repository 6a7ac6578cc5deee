#include "views/3d/earth_sphere_geometry.h"

#include <QByteArray>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <cmath>
#include <numbers>
#include <vector>

namespace leme::views {

namespace {

constexpr int kFloatsPerVertex = 8;  // position, normal, texture coordinates

template <typename T>
QByteArray bytesOf(const std::vector<T>& values) {
    return {reinterpret_cast<const char*>(values.data()),
            static_cast<qsizetype>(values.size() * sizeof(T))};
}

}  // namespace

EarthSphereGeometry::EarthSphereGeometry(int latitudeSteps, int longitudeSteps,
                                         Qt3DCore::QNode* parent)
    : Qt3DCore::QGeometry(parent) {
    // Vertices on a (latitude x longitude) grid, the seam column doubled so u runs 0..1.
    std::vector<float> vertices;
    vertices.reserve(
        static_cast<std::size_t>((latitudeSteps + 1) * (longitudeSteps + 1) * kFloatsPerVertex));
    for (int row = 0; row <= latitudeSteps; ++row) {
        const double v = static_cast<double>(row) / latitudeSteps;
        const double latitude = (v - 0.5) * std::numbers::pi;
        for (int column = 0; column <= longitudeSteps; ++column) {
            const double u = static_cast<double>(column) / longitudeSteps;
            const double longitude = (u - 0.5) * 2.0 * std::numbers::pi;
            const auto x = static_cast<float>(std::cos(latitude) * std::cos(longitude));
            const auto y = static_cast<float>(std::cos(latitude) * std::sin(longitude));
            const auto z = static_cast<float>(std::sin(latitude));
            vertices.insert(vertices.end(),
                            {x, y, z, x, y, z, static_cast<float>(u), static_cast<float>(v)});
        }
    }
    std::vector<quint32> indices;
    const auto at = [longitudeSteps](int row, int column) {
        return static_cast<quint32>(row * (longitudeSteps + 1) + column);
    };
    for (int row = 0; row < latitudeSteps; ++row) {
        for (int column = 0; column < longitudeSteps; ++column) {
            // Counter-clockwise seen from outside.
            indices.insert(indices.end(),
                           {at(row, column), at(row, column + 1), at(row + 1, column + 1),
                            at(row, column), at(row + 1, column + 1), at(row + 1, column)});
        }
    }
    indexCount_ = static_cast<int>(indices.size());

    auto* vertexBuffer = new Qt3DCore::QBuffer(this);
    vertexBuffer->setData(bytesOf(vertices));
    const auto vertexCount = static_cast<uint>(vertices.size() / kFloatsPerVertex);
    constexpr uint stride = kFloatsPerVertex * sizeof(float);
    const auto addVertexAttribute = [&](const QString& name, uint size, uint offset) {
        auto* attribute = new Qt3DCore::QAttribute(vertexBuffer, name, Qt3DCore::QAttribute::Float,
                                                   size, vertexCount, offset, stride, this);
        attribute->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
        addAttribute(attribute);
    };
    addVertexAttribute(Qt3DCore::QAttribute::defaultPositionAttributeName(), 3, 0);
    addVertexAttribute(Qt3DCore::QAttribute::defaultNormalAttributeName(), 3, 3 * sizeof(float));
    addVertexAttribute(Qt3DCore::QAttribute::defaultTextureCoordinateAttributeName(), 2,
                       6 * sizeof(float));

    auto* indexBuffer = new Qt3DCore::QBuffer(this);
    indexBuffer->setData(bytesOf(indices));
    auto* indexAttribute = new Qt3DCore::QAttribute(this);
    indexAttribute->setBuffer(indexBuffer);
    indexAttribute->setAttributeType(Qt3DCore::QAttribute::IndexAttribute);
    indexAttribute->setVertexBaseType(Qt3DCore::QAttribute::UnsignedInt);
    indexAttribute->setCount(static_cast<uint>(indices.size()));
    addAttribute(indexAttribute);
}

}  // namespace leme::views
