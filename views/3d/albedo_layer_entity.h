#pragma once
// An albedo layer on the Earth (thesis Figs 6.47, 6.50, 6.51): the cells of the albedo grid
// (row 0 at the South Pole, column 0 at longitude -180 deg, as models/illumination/albedo_grid.h)
// drawn just above the surface, translucent, in false colour from blue (low) to red (high):
// the reflectivity table, the simulated albedo (reflectivity x cos of the Sun on lit cells; dark
// cells left clear), the cells the spacecraft sees, or the cells one sensor sees (Fig 6.63):
// those lit show the albedo they send, those dark a faint grey, so the footprint reads.
// The cells are the texels of one image on a sphere just above the Earth (sampled Nearest, so
// each cell keeps one flat colour): a recolour writes the image and uploads it, and the sphere
// stays the same few thousand triangles for any grid. Mesa without a GPU pays for every triangle
// in every frame, and a quad per cell made the baseline's orbit frame ten times dearer (the
// performance scenario's million cells would have been six million vertices).

#include <QList>
#include <QVector4D>
#include <Qt3DCore/QEntity>

namespace leme::views {

class ImageTexture;

class AlbedoLayerEntity : public Qt3DCore::QEntity {
    Q_OBJECT
  public:
    enum class Layer { Reflectivity, SimulatedAlbedo, SeenBySpacecraft, SeenBySensor };
    static constexpr quint16 kSeenBySpacecraft = 1;  // visibility bit 0; bit 1 + i: CSS i + 1
    static const QVector4D kDarkSeenColour;

    explicit AlbedoLayerEntity(Qt3DCore::QNode* parent = nullptr);

    // latitudeCount x longitudeCount values 0..1, row-major from the South Pole.
    void setGrid(int latitudeCount, int longitudeCount, const QList<float>& reflectivity);
    // cos of the Sun's zenith angle per cell, 0 where dark (AlbedoGrid::sunCosine).
    void setSunCosines(const QList<float>& sunCosines);
    // Per cell kSeenBySpacecraft | (1 << (1 + sensor)) for each sensor whose plane faces it.
    void setVisibility(const QList<quint16>& visibility);
    // Both at once, recoloured once: what a refresh from the model brings.
    void setCellState(const QList<float>& sunCosines, const QList<quint16>& visibility);
    void setLayer(Layer layer);
    // The sensor (0: CSS1) of Layer::SeenBySensor.
    void setSensor(int sensor);
    int sensor() const { return sensor_; }
    // The colour a cell is drawn in (RGBA; alpha 0: clear), as its texel gets it.
    QVector4D cellColour(int cell) const;
    void setOpacity(float opacity);
    Layer layer() const { return layer_; }
    int cellCount() const { return latitudeCount_ * longitudeCount_; }
    int latitudeCount() const { return latitudeCount_; }
    int longitudeCount() const { return longitudeCount_; }
    const QList<quint16>& visibility() const { return visibility_; }

    // The false-colour scale: 0 blue, 0.5 green, 1 red.
    static QVector4D falseColour(float value, float alpha);

  private:
    void recolour();

    int latitudeCount_ = 0;
    int longitudeCount_ = 0;
    QList<float> reflectivity_;
    QList<float> sunCosines_;
    QList<quint16> visibility_;
    int sensor_ = 0;
    Layer layer_ = Layer::Reflectivity;
    float opacity_ = 0.6f;
    ImageTexture* cells_;
};

}  // namespace leme::views
