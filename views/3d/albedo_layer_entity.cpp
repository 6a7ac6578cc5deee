#include "views/3d/albedo_layer_entity.h"

#include <QImage>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QTextureWrapMode>
#include <algorithm>
#include <cmath>

#include "views/3d/earth_sphere_geometry.h"
#include "views/3d/image_texture.h"
#include "views/3d/unlit_material.h"

namespace leme::views {

namespace {

// Earth radii: just above the textured surface. The layer's facets sag inside their sphere by
// at most 1 - cos(3.6 deg) = 0.002 (half a 5 deg facet's diagonal), and the Earth's own facets
// lie inside it: the Earth never pokes through.
constexpr float kLayerRadius = 1.004f;

quint8 byte(float unit) {
    return static_cast<quint8>(std::lround(std::clamp(unit, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

const QVector4D AlbedoLayerEntity::kDarkSeenColour(0.55f, 0.55f, 0.6f, 0.35f);

AlbedoLayerEntity::AlbedoLayerEntity(Qt3DCore::QNode* parent)
    : Qt3DCore::QEntity(parent), cells_(new ImageTexture) {
    auto* sphere = new Qt3DRender::QGeometryRenderer;
    auto* geometry = new EarthSphereGeometry(36, 72, sphere);
    sphere->setGeometry(geometry);
    sphere->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    sphere->setVertexCount(geometry->indexCount());
    addComponent(sphere);
    auto* transform = new Qt3DCore::QTransform;
    transform->setScale(kLayerRadius);
    addComponent(transform);
    auto* texture = new Qt3DRender::QTexture2D;
    texture->setGenerateMipMaps(false);
    texture->setMinificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Nearest);
    texture->wrapMode()->setX(Qt3DRender::QTextureWrapMode::Repeat);       // round in longitude
    texture->wrapMode()->setY(Qt3DRender::QTextureWrapMode::ClampToEdge);  // stops at the poles
    texture->addTextureImage(cells_);
    auto* material =
        new UnlitMaterial(QColor(255, 255, 255), nullptr, UnlitMaterial::Colouring::Texture);
    material->setTexture(texture);
    addComponent(material);
}

QVector4D AlbedoLayerEntity::falseColour(float value, float alpha) {
    // Hue from 240 deg (blue) down to 0 deg (red) at full saturation and value, in closed form:
    // a million-cell grid is recoloured every second on the GUI thread.
    const float hue = (1.0f - std::clamp(value, 0.0f, 1.0f)) * 4.0f;  // sixths of a turn, 0..4
    const int sector = std::min(static_cast<int>(hue), 3);
    const float f = hue - static_cast<float>(sector);
    switch (sector) {
        case 0:
            return {1.0f, f, 0.0f, alpha};  // red to yellow
        case 1:
            return {1.0f - f, 1.0f, 0.0f, alpha};  // yellow to green
        case 2:
            return {0.0f, 1.0f, f, alpha};  // green to cyan
        default:
            return {0.0f, 1.0f - f, 1.0f, alpha};  // cyan to blue
    }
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

void AlbedoLayerEntity::recolour() {
    if (cellCount() == 0) return;
    // Row 0 (the South Pole) at v = 0, column 0 (-180 deg) at u = 0: EarthSphereGeometry's map.
    QImage image(longitudeCount_, latitudeCount_, QImage::Format_RGBA8888);
    for (int row = 0; row < latitudeCount_; ++row) {
        uchar* line = image.scanLine(row);
        for (int column = 0; column < longitudeCount_; ++column) {
            const QVector4D colour = cellColour(row * longitudeCount_ + column);
            uchar* texel = line + 4 * column;
            texel[0] = byte(colour.x());
            texel[1] = byte(colour.y());
            texel[2] = byte(colour.z());
            texel[3] = byte(colour.w());
        }
    }
    cells_->setImage(image);
}

}  // namespace leme::views
