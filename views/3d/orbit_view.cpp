#include "views/3d/orbit_view.h"

#include <QComboBox>
#include <QFileInfo>
#include <QImageReader>
#include <QQuaternion>
#include <QSpinBox>
#include <QToolBar>
#include <QUrl>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QConeMesh>
#include <Qt3DExtras/QDiffuseMapMaterial>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QTextureImage>
#include <array>
#include <numbers>

#include "views/3d/earth_sphere_geometry.h"
#include "views/3d/orbit_tube_geometry.h"
#include "views/3d/scene_change.h"
#include "views/3d/triangle_mesh.h"
#include "views/3d/unlit_material.h"
#include "views/3d/vertex_mesh.h"

namespace leme::views {

const QColor OrbitView::kOrbitColour(235, 235, 245);
const QColor OrbitView::kSpacecraftColour(90, 255, 110);
const QColor OrbitView::kSunColour(255, 200, 0);
const char* const OrbitView::kDefaultEarthTexture = "/usr/share/xplanet/images/earth.jpg";

namespace {

constexpr float kAxisLength = 2.2f;  // Earth radii
const std::array<QColor, 3> kAxisColours{QColor(230, 40, 40), QColor(40, 200, 60),
                                         QColor(60, 110, 255)};
const QColor kOceanColour(30, 70, 150);
const QColor kShadowColour(110, 100, 170, 90);

Qt3DCore::QEntity* makeLineEntity(Qt3DCore::QEntity* parent, VertexMesh* mesh, const QColor& colour,
                                  float width) {
    auto* entity = new Qt3DCore::QEntity(parent);
    auto* material = new UnlitMaterial(colour);
    material->setLineWidth(width);
    entity->addComponent(mesh);
    entity->addComponent(material);
    return entity;
}

Qt3DCore::QTransform* makeMarker(Qt3DCore::QEntity* parent, float radius, const QColor& colour) {
    auto* entity = new Qt3DCore::QEntity(parent);
    auto* mesh = new Qt3DExtras::QSphereMesh;
    mesh->setRadius(radius);
    mesh->setRings(12);
    mesh->setSlices(16);
    auto* transform = new Qt3DCore::QTransform;
    entity->addComponent(mesh);
    entity->addComponent(transform);
    entity->addComponent(new UnlitMaterial(colour));
    return transform;
}

}  // namespace

OrbitView::OrbitView(QWidget* parent)
    : Scene3DWidget(parent),
      earth_(new Qt3DCore::QEntity(sceneRoot())),
      earthTransform_(new Qt3DCore::QTransform),
      earthSurface_(new Qt3DCore::QEntity(earth_)),
      albedoLayer_(new AlbedoLayerEntity(earth_)),
      sunLight_(new Qt3DRender::QDirectionalLight),
      sunLine_(new VertexMesh(Qt3DRender::QGeometryRenderer::Lines)),
      sunMarkerTransform_(nullptr),
      shadowConeTransform_(new Qt3DCore::QTransform),
      orbitTube_(new TriangleMesh),
      spacecraftTransform_(nullptr) {
    setClearColour(QColor(8, 10, 20));
    auto* light = new Qt3DCore::QEntity(sceneRoot());
    light->addComponent(sunLight_);
    buildAxes();
    buildEarth();
    buildShadowCone();
    makeLineEntity(sceneRoot(), sunLine_, kSunColour, 2.0f);
    sunMarkerTransform_ = makeMarker(sceneRoot(), 0.15f, kSunColour);
    // Unlit, so the orbit reads as an annotation in one colour on the night side too.
    auto* tube = new Qt3DCore::QEntity(sceneRoot());
    tube->addComponent(orbitTube_);
    tube->addComponent(new UnlitMaterial(kOrbitColour));
    spacecraftTransform_ = makeMarker(sceneRoot(), 0.06f, kSpacecraftColour);
    camera()->lens()->setPerspectiveProjection(40.0f, 4.0f / 3.0f, 0.01f, 200.0f);
    setHomeView(QVector3D(5.5f, -3.5f, 2.8f), QVector3D(), QVector3D(0.0f, 0.0f, 1.0f));
    setCameraSpeeds(10.0f, 180.0f);
    setSunDirection(sunDirection_);
    setSpacecraftPosition(QVector3D(static_cast<float>(kEarthRadius + 700e3), 0.0f, 0.0f));
    setAlbedoLayerVisible(false);
    buildToolBar();
    sortTranslucentEntities();
}

void OrbitView::buildToolBar() {
    auto* layers = new QComboBox(this);
    layers->setObjectName(QStringLiteral("AlbedoLayerChoice"));
    layers->setToolTip(tr("Albedo layer drawn on the Earth"));
    layers->addItem(tr("No albedo layer"));
    layers->addItem(tr("Reflectivity"));
    layers->addItem(tr("Simulated albedo"));
    layers->addItem(tr("Cells the spacecraft sees"));
    for (int i = 1; i <= 8; ++i) layers->addItem(tr("Cells CSS%1 sees").arg(i));
    connect(layers, &QComboBox::currentIndexChanged, this, [this](int index) {
        using Layer = AlbedoLayerEntity::Layer;
        if (index <= 0)
            setAlbedoLayerVisible(false);
        else if (index == 1)
            showAlbedoLayer(Layer::Reflectivity);
        else if (index == 2)
            showAlbedoLayer(Layer::SimulatedAlbedo);
        else if (index == 3)
            showAlbedoLayer(Layer::SeenBySpacecraft);
        else
            showAlbedoLayer(Layer::SeenBySensor, index - 4);
    });
    toolBar()->addWidget(layers);
    auto* opacity = new QSpinBox(this);
    opacity->setToolTip(tr("Opacity of the albedo layer"));
    opacity->setRange(5, 100);
    opacity->setSingleStep(5);
    opacity->setValue(60);
    opacity->setSuffix(tr(" %"));
    connect(opacity, &QSpinBox::valueChanged, this, [this](int percent) {
        const SceneChange change(*this);
        albedoLayer_->setOpacity(static_cast<float>(percent) / 100.0f);
    });
    toolBar()->addWidget(opacity);
    // Without the xplanet map the Earth is the reflectivity table, opaque, once it is fed.
    if (!earthTextured_) {
        opacity->setValue(100);
        layers->setCurrentIndex(1);
    }
}

void OrbitView::showAlbedoLayer(AlbedoLayerEntity::Layer layer, int sensor) {
    const SceneChange change(*this);
    albedoLayer_->setSensor(sensor);
    albedoLayer_->setLayer(layer);
    setAlbedoLayerVisible(true);
}

bool OrbitView::albedoLayerVisible() const { return albedoLayer_->isEnabled(); }

QVector3D OrbitView::toScene(const QVector3D& positionMetres) {
    return positionMetres / static_cast<float>(kEarthRadius);
}

void OrbitView::buildAxes() {
    for (int axis = 0; axis < 3; ++axis) {
        QVector3D tip;
        tip[axis] = kAxisLength;
        auto* mesh = new VertexMesh(Qt3DRender::QGeometryRenderer::Lines);
        mesh->setPositions({QVector3D(), tip});
        makeLineEntity(sceneRoot(), mesh, kAxisColours[static_cast<std::size_t>(axis)], 2.0f);
    }
}

void OrbitView::buildEarth() {
    earth_->addComponent(earthTransform_);
    auto* sphere = new Qt3DRender::QGeometryRenderer;
    auto* geometry = new EarthSphereGeometry(36, 72, sphere);
    sphere->setGeometry(geometry);
    sphere->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    sphere->setVertexCount(geometry->indexCount());
    earthSurface_->addComponent(sphere);
    if (!setEarthTexture(QString::fromLatin1(kDefaultEarthTexture))) setEarthTexture(QString());
}

bool OrbitView::setEarthTexture(const QString& path) {
    const SceneChange change(*this);
    Qt3DRender::QMaterial* material = nullptr;
    // QTextureLoader reports nothing on a missing file; check first so the fallback is certain.
    const bool readable = !path.isEmpty() && QImageReader(path).canRead();
    if (readable) {
        auto* textured = new Qt3DExtras::QDiffuseMapMaterial;
        auto* texture = new Qt3DRender::QTexture2D;
        auto* image = new Qt3DRender::QTextureImage;
        image->setSource(QUrl::fromLocalFile(QFileInfo(path).absoluteFilePath()));
        image->setMirrored(true);  // row 0 of the file (the North) at v = 1
        texture->addTextureImage(image);
        texture->setMinificationFilter(Qt3DRender::QAbstractTexture::LinearMipMapLinear);
        texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Linear);
        texture->setGenerateMipMaps(true);
        textured->setDiffuse(texture);
        textured->setAmbient(QColor(70, 70, 80));
        textured->setSpecular(QColor(0, 0, 0));
        textured->setShininess(1.0f);
        material = textured;
    } else {
        auto* plain = new Qt3DExtras::QDiffuseSpecularMaterial;
        plain->setAmbient(kOceanColour.darker(300));
        plain->setDiffuse(kOceanColour);
        plain->setSpecular(QColor(20, 20, 20));
        material = plain;
    }
    if (earthMaterial_ != nullptr) {
        earthSurface_->removeComponent(earthMaterial_);
        delete earthMaterial_;  // now, with the scene held (a deleteLater would run outside it)
    }
    earthMaterial_ = material;
    earthSurface_->addComponent(material);
    earthTextured_ = readable;
    return readable;
}

void OrbitView::buildShadowCone() {
    // The umbra narrows from one Earth radius at the Earth to a point 217 radii away; we draw its
    // first kShadowConeLength radii, which hold every Earth orbit but the highest.
    const auto umbraLength =
        static_cast<float>(kAstronomicalUnit / (kSunRadius - kEarthRadius));  // Earth radii
    auto* cone = new Qt3DCore::QEntity(sceneRoot());
    auto* mesh = new Qt3DExtras::QConeMesh;
    mesh->setBottomRadius(1.0f);
    mesh->setTopRadius(1.0f - kShadowConeLength / umbraLength);
    mesh->setLength(kShadowConeLength);
    mesh->setHasBottomEndcap(false);
    mesh->setHasTopEndcap(true);
    mesh->setSlices(64);
    mesh->setRings(8);
    cone->addComponent(mesh);
    cone->addComponent(shadowConeTransform_);
    cone->addComponent(new UnlitMaterial(kShadowColour));
}

void OrbitView::setOrbit(const QList<QVector3D>& positionsMetres) {
    const SceneChange change(*this);
    QList<QVector3D> points;
    points.reserve(positionsMetres.size());
    for (const QVector3D& position : positionsMetres) points << toScene(position);
    orbitTube_->setData(orbitTube(points, kOrbitTubeRadius));
}

int OrbitView::orbitTriangleCount() const { return orbitTube_->triangleCount(); }

void OrbitView::setSpacecraftPosition(const QVector3D& positionMetres) {
    const SceneChange change(*this);
    spacecraftPosition_ = toScene(positionMetres);
    spacecraftTransform_->setTranslation(spacecraftPosition_);
}

void OrbitView::setSunDirection(const QVector3D& sunJ2000) {
    const SceneChange change(*this);
    if (sunJ2000.lengthSquared() <= 0.0f) return;
    sunDirection_ = sunJ2000.normalized();
    sunLight_->setWorldDirection(-sunDirection_);
    const QVector3D marker = kSunMarkerDistance * sunDirection_;
    sunLine_->setPositions({QVector3D(), marker});
    sunMarkerTransform_->setTranslation(marker);
    // The cone mesh runs along +Y, wide end (bottom) at -Y: its axis goes away from the Sun and
    // its wide end sits at the Earth's centre.
    shadowConeTransform_->setRotation(
        QQuaternion::rotationTo(QVector3D(0.0f, 1.0f, 0.0f), -sunDirection_));
    shadowConeTransform_->setTranslation(-0.5f * kShadowConeLength * sunDirection_);
}

void OrbitView::setGmst(double gmst) {
    const SceneChange change(*this);
    gmst_ = gmst;
    const auto degrees = static_cast<float>(gmst * 180.0 / std::numbers::pi);
    earthTransform_->setRotation(QQuaternion::fromAxisAndAngle(0.0f, 0.0f, 1.0f, degrees));
}

void OrbitView::setAlbedoLayerVisible(bool visible) {
    const SceneChange change(*this);
    const bool changed = visible != albedoLayer_->isEnabled();
    albedoLayer_->setEnabled(visible);
    if (changed) Q_EMIT albedoLayerVisibilityChanged(visible);
}

}  // namespace leme::views
