#pragma once
// The orbit view (thesis Fig 5.17), in the J2000/ECI frame and in Earth radii (Qt 3D picking
// loses precision with far planes above about 1e5): the Earth textured and turned by the
// Greenwich sidereal angle, lit from the Sun, the ECI axes (RGB), the Sun direction, the
// umbral shadow cone, the orbit as a tube in scale, the spacecraft marker, and optional
// albedo layers on the Earth. Fed by plain setters; positions in metres.

#include <QList>
#include <QVector3D>

#include "views/3d/albedo_layer_entity.h"
#include "views/3d/scene_3d_widget.h"

namespace Qt3DCore {
class QTransform;
}
namespace Qt3DRender {
class QDirectionalLight;
class QMaterial;
}  // namespace Qt3DRender

namespace leme::views {

class TriangleMesh;
class UnlitMaterial;
class VertexMesh;

class OrbitView : public Scene3DWidget {
    Q_OBJECT
  public:
    static constexpr double kEarthRadius = 6378137.0;            // m, the scene's unit (WGS-84)
    static constexpr double kSunRadius = 6.957e8;                // m
    static constexpr double kAstronomicalUnit = 1.495978707e11;  // m
    static constexpr float kShadowConeLength = 6.0f;             // Earth radii drawn of the umbra
    static constexpr float kSunMarkerDistance = 3.5f;            // Earth radii
    static constexpr float kOrbitTubeRadius = 0.008f;            // Earth radii (51 km)
    static const QColor kOrbitColour;
    static const QColor kSpacecraftColour;
    static const QColor kSunColour;
    static const char* const kDefaultEarthTexture;

    explicit OrbitView(QWidget* parent = nullptr);

    // Positions along the orbit, J2000, m (e.g. one period sampled from SCDyn_Y_Position_J).
    void setOrbit(const QList<QVector3D>& positionsMetres);
    int orbitTriangleCount() const;
    void setSpacecraftPosition(const QVector3D& positionMetres);
    // Direction from the Earth to the Sun, J2000 (Sun_Y_Direction_J), any length.
    void setSunDirection(const QVector3D& sunJ2000);
    // Greenwich mean sidereal angle, rad: turns the Earth-fixed frame about Z.
    void setGmst(double gmst);
    // An equirectangular map; false (and a plain ocean colour) when the file cannot be read.
    bool setEarthTexture(const QString& path);
    bool earthTextured() const { return earthTextured_; }

    AlbedoLayerEntity* albedoLayer() const { return albedoLayer_; }
    void setAlbedoLayerVisible(bool visible);
    bool albedoLayerVisible() const;
    // The toolbar's choice: a layer (with its sensor for SeenBySensor) shown, or none.
    void showAlbedoLayer(AlbedoLayerEntity::Layer layer, int sensor = 0);

  Q_SIGNALS:
    // The layer was shown or hidden: whoever feeds it can start or stop.
    void albedoLayerVisibilityChanged(bool visible);

  public:
    // Scene coordinates (Earth radii) of a J2000 position in metres.
    static QVector3D toScene(const QVector3D& positionMetres);
    QVector3D spacecraftScenePosition() const { return spacecraftPosition_; }
    QVector3D sunSceneDirection() const { return sunDirection_; }
    double gmst() const { return gmst_; }

  private:
    void buildAxes();
    void buildEarth();
    void buildShadowCone();
    void buildToolBar();

    Qt3DCore::QEntity* earth_;
    Qt3DCore::QTransform* earthTransform_;
    Qt3DCore::QEntity* earthSurface_;
    Qt3DRender::QMaterial* earthMaterial_ = nullptr;
    AlbedoLayerEntity* albedoLayer_;
    Qt3DRender::QDirectionalLight* sunLight_;
    VertexMesh* sunLine_;
    Qt3DCore::QTransform* sunMarkerTransform_;
    Qt3DCore::QTransform* shadowConeTransform_;
    TriangleMesh* orbitTube_;
    Qt3DCore::QTransform* spacecraftTransform_;
    QVector3D spacecraftPosition_;
    QVector3D sunDirection_{1.0f, 0.0f, 0.0f};
    double gmst_ = 0.0;
    bool earthTextured_ = false;
};

}  // namespace leme::views
