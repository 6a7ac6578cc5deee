#include "views/3d/albedo_layer_entity.h"

#include <QColor>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "views/3d/unlit_material.h"
#include "views/3d/vertex_mesh.h"

namespace leme::views {

namespace {

constexpr float kLayerRadius = 1.004f;  // Earth radii: just above the textured surface
constexpr int kVerticesPerQuad = 6;     // two triangles; each cell has one flat colour
// Flat quads sag inside the sphere by 1 - cos(half their diagonal); pieces of at most 2 deg keep
// that below the layer's height, so the Earth never pokes through a coarse cell.
constexpr double kMaxPieceDegrees = 2.0;

}  // namespace

const QVector4D AlbedoLayerEntity::kDarkSeenColour(0.55f, 0.55f, 0.6f, 0.35f);

AlbedoLayerEntity::AlbedoLayerEntity(Qt3DCore::QNode* parent)
    : Qt3DCore::QEntity(parent), mesh_(new VertexMesh(Qt3DRender::QGeometryRenderer::Triangles)) {
    addComponent(mesh_);
    addComponent(
        new UnlitMaterial(QColor(255, 255, 255), nullptr, UnlitMaterial::Colouring::PerVertex));
}

QVector4D AlbedoLayerEntity::falseColour(float value, float alpha) {
    const float t = std::clamp(value, 0.0f, 1.0f);
    // Hue 240 deg (blue) down to 0 deg (red).
    const QColor colour = QColor::fromHsvF((1.0f - t) * (2.0f / 3.0f), 1.0f, 1.0f);
    return {static_cast<float>(colour.redF()), static_cast<float>(colour.greenF()),
            static_cast<float>(colour.blueF()), alpha};
}

void AlbedoLayerEntity::setGrid(int latitudeCount, int longitudeCount,
                                const QList<float>& reflectivity) {
    if (latitudeCount <= 0 || longitudeCount <= 0 ||
        reflectivity.size() != qsizetype{latitudeCount} * longitudeCount)
        return;
    const bool resized = latitudeCount != latitudeCount_ || longitudeCount != longitudeCount_;
    if (!resized && reflectivity == reflectivity_) return;  // a refresh of the same table
    latitudeCount_ = latitudeCount;
    longitudeCount_ = longitudeCount;
    reflectivity_ = reflectivity;
    if (resized) {
        sunCosines_.clear();
        visibility_.clear();
        rebuildGeometry();
    }
    recolour();
}

void AlbedoLayerEntity::setSunCosines(const QList<float>& sunCosines) {
    if (sunCosines.size() != cellCount()) return;
    sunCosines_ = sunCosines;
    if (layer_ != Layer::Reflectivity) recolour();
}

void AlbedoLayerEntity::setVisibility(const QList<quint16>& visibility) {
    if (visibility.size() != cellCount()) return;
    visibility_ = visibility;
    if (layer_ == Layer::SeenBySpacecraft || layer_ == Layer::SeenBySensor) recolour();
}

void AlbedoLayerEntity::setCellState(const QList<float>& sunCosines,
                                     const QList<quint16>& visibility) {
    if (sunCosines.size() != cellCount() || visibility.size() != cellCount()) return;
    sunCosines_ = sunCosines;
    visibility_ = visibility;
    if (layer_ != Layer::Reflectivity) recolour();
}

void AlbedoLayerEntity::setSensor(int sensor) {
    sensor_ = std::clamp(sensor, 0, 14);
    if (layer_ == Layer::SeenBySensor) recolour();
}

QVector4D AlbedoLayerEntity::cellColour(int cell) const {
    if (cell < 0 || cell >= cellCount()) return {};
    const float rho = reflectivity_[cell];
    if (layer_ == Layer::Reflectivity) return falseColour(rho, opacity_);
    const float sun = sunCosines_.size() == cellCount() ? sunCosines_[cell] : 0.0f;
    if (layer_ != Layer::SimulatedAlbedo) {
        const quint16 bit = layer_ == Layer::SeenBySpacecraft
                                ? kSeenBySpacecraft
                                : static_cast<quint16>(1u << (1 + sensor_));
        const bool seen = visibility_.size() == cellCount() && (visibility_[cell] & bit) != 0;
        if (!seen) return {0.0f, 0.0f, 0.0f, 0.0f};
        if (sun <= 0.0f) return kDarkSeenColour;
    }
    return sun > 0.0f ? falseColour(rho * sun, opacity_) : QVector4D(0.0f, 0.0f, 0.0f, 0.0f);
}

void AlbedoLayerEntity::setLayer(Layer layer) {
    layer_ = layer;
    recolour();
}

void AlbedoLayerEntity::setOpacity(float opacity) {
    opacity_ = std::clamp(opacity, 0.0f, 1.0f);
    recolour();
}

void AlbedoLayerEntity::rebuildGeometry() {
    const int latitudePieces =
        static_cast<int>(std::ceil(180.0 / latitudeCount_ / kMaxPieceDegrees));
    const int longitudePieces =
        static_cast<int>(std::ceil(360.0 / longitudeCount_ / kMaxPieceDegrees));
    verticesPerCell_ = kVerticesPerQuad * latitudePieces * longitudePieces;
    QList<QVector3D> positions;
    positions.reserve(cellCount() * verticesPerCell_);
    const int rows = latitudeCount_ * latitudePieces;
    const int columns = longitudeCount_ * longitudePieces;
    const auto point = [rows, columns](int row, int column) {
        const double latitude = (static_cast<double>(row) / rows - 0.5) * std::numbers::pi;
        const double longitude =
            (static_cast<double>(column) / columns - 0.5) * 2.0 * std::numbers::pi;
        return kLayerRadius *
               QVector3D(static_cast<float>(std::cos(latitude) * std::cos(longitude)),
                         static_cast<float>(std::cos(latitude) * std::sin(longitude)),
                         static_cast<float>(std::sin(latitude)));
    };
    // Cell by cell, so the colours go in the same order.
    for (int cellRow = 0; cellRow < latitudeCount_; ++cellRow) {
        for (int cellColumn = 0; cellColumn < longitudeCount_; ++cellColumn) {
            for (int i = 0; i < latitudePieces; ++i) {
                for (int j = 0; j < longitudePieces; ++j) {
                    const int row = cellRow * latitudePieces + i;
                    const int column = cellColumn * longitudePieces + j;
                    positions << point(row, column) << point(row, column + 1)
                              << point(row + 1, column + 1) << point(row, column)
                              << point(row + 1, column + 1) << point(row + 1, column);
                }
            }
        }
    }
    mesh_->setPositions(positions);
}

void AlbedoLayerEntity::recolour() {
    if (cellCount() == 0) return;
    QList<QVector4D> colours;
    colours.reserve(cellCount() * verticesPerCell_);
    for (int cell = 0; cell < cellCount(); ++cell) {
        const QVector4D colour = cellColour(cell);
        for (int vertex = 0; vertex < verticesPerCell_; ++vertex) colours << colour;
    }
    mesh_->setColours(colours);
}

}  // namespace leme::views
