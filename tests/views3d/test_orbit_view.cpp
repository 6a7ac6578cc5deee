// The orbit view renders under Xvfb with Mesa: not blank, the Earth, the spacecraft and the Sun
// where their positions put them, the Earth turning with the sidereal angle, the albedo layer.

#include <QTest>
#include <cmath>
#include <numbers>

#include "view_test_support.h"
#include "views/3d/orbit_view.h"
#include "views/3d/scene_change.h"

using leme::views::AlbedoLayerEntity;
using leme::views::OrbitView;
using namespace leme::views::test;

namespace {

const QSize kFrameSize(800, 600);

// The baseline's circular orbit (scenarios/baseline: 700 km, 98.2 deg, RAAN 337.5 deg), J2000, m.
QList<QVector3D> baselineOrbit(int samples) {
    const double radius = 7078137.0;
    const double inclination = 98.2 * std::numbers::pi / 180.0;
    const double raan = 337.5 * std::numbers::pi / 180.0;
    QList<QVector3D> positions;
    for (int i = 0; i <= samples; ++i) {
        const double u = 2.0 * std::numbers::pi * i / samples;  // argument of latitude
        const double x = std::cos(u);
        const double y = std::sin(u) * std::cos(inclination);
        const double z = std::sin(u) * std::sin(inclination);
        positions << QVector3D(
            static_cast<float>(radius * (x * std::cos(raan) - y * std::sin(raan))),
            static_cast<float>(radius * (x * std::sin(raan) + y * std::cos(raan))),
            static_cast<float>(radius * z));
    }
    return positions;
}

}  // namespace

class OrbitViewTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        const QString problem = openGlProblem();
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void rendersEarthOrbitSpacecraftAndSun() {
        OrbitView view;
        const QList<QVector3D> orbit = baselineOrbit(240);
        view.setOrbit(orbit);
        view.setSpacecraftPosition(orbit[20]);
        view.setSunDirection(QVector3D(1.0f, 0.0f, 0.0f));  // the March equinox
        view.setGmst(0.0);
        const QImage frame = showAndCapture(view, kFrameSize);
        QVERIFY2(!frame.isNull(), "no frame rendered (no OpenGL?)");
        saveFrame(frame, QStringLiteral("view-orbit.png"));
        const int drawn = countPixelsDifferentFrom(frame, view.clearColour(), 2);
        QVERIFY2(drawn > frame.width() * frame.height() / 10,
                 qPrintable(QStringLiteral("only %1 pixels drawn").arg(drawn)));
        // The Earth's lit limb towards the Sun is not the background.
        const QPointF earth = view.projectToFrame(QVector3D(0.7f, 0.0f, 0.0f), frame.size());
        QVERIFY(!nearColour(frame.pixelColor(earth.toPoint()), view.clearColour(), 10));
        const QPointF spacecraft =
            view.projectToFrame(view.spacecraftScenePosition(), frame.size());
        QVERIFY(
            nearColour(frame.pixelColor(spacecraft.toPoint()), OrbitView::kSpacecraftColour, 10));
        const QPointF sun = view.projectToFrame(
            OrbitView::kSunMarkerDistance * view.sunSceneDirection(), frame.size());
        QVERIFY(nearColour(frame.pixelColor(sun.toPoint()), OrbitView::kSunColour, 10));
        // A quarter of an orbit on, over the North Pole: a point of the orbit line itself.
        const QPointF orbitPoint = view.projectToFrame(OrbitView::toScene(orbit[60]), frame.size());
        QVERIFY(countPixelsNear(frame, QLineF(orbitPoint, orbitPoint), 2.5, OrbitView::kOrbitColour,
                                12) > 0);
    }

    void earthTurnsWithSiderealTime() {
        OrbitView view;
        QVERIFY2(view.earthTextured(), OrbitView::kDefaultEarthTexture);
        view.setSunDirection(QVector3D(1.0f, -1.0f, 0.3f));  // light the side facing the camera
        view.setGmst(0.0);
        const QImage before = showAndCapture(view, kFrameSize);
        QVERIFY(!before.isNull());
        view.setGmst(std::numbers::pi / 2);
        const QImage after = nextFrame(view);
        const QPointF centre = view.projectToFrame(QVector3D(), before.size());
        const QRect disc(centre.toPoint() - QPoint(60, 60), QSize(121, 121));
        QVERIFY(pixelsThatDiffer(before, after, disc) > disc.width() * disc.height() / 10);
    }

    void albedoLayerShowsTheReflectivity() {
        OrbitView view;
        view.setSunDirection(QVector3D(1.0f, -1.0f, 0.3f));
        const QImage plain = showAndCapture(view, kFrameSize);
        QVERIFY(!plain.isNull());
        // 10 deg x 10 deg cells, bright towards the poles as the TOMS table is.
        const int rows = 18;
        const int columns = 36;
        QList<float> reflectivity;
        for (int row = 0; row < rows; ++row)
            for (int column = 0; column < columns; ++column)
                reflectivity << static_cast<float>(std::abs(row - 8.5) / 8.5);
        {
            const leme::views::SceneChange change(view);  // the layer's nodes, not a setter
            view.albedoLayer()->setGrid(rows, columns, reflectivity);
            view.albedoLayer()->setOpacity(0.8f);
        }
        view.setAlbedoLayerVisible(true);
        const QImage layered = nextFrame(view);
        saveFrame(layered, QStringLiteral("view-orbit-albedo.png"));
        const QPointF centre = view.projectToFrame(QVector3D(), plain.size());
        const QRect disc(centre.toPoint() - QPoint(60, 60), QSize(121, 121));
        QVERIFY(pixelsThatDiffer(plain, layered, disc) > disc.width() * disc.height() / 2);
        // Near the equator the layer is blue (low reflectivity).
        const QColor equator = layered.pixelColor(
            view.projectToFrame(QVector3D(0.98f, -0.2f, 0.0f), layered.size()).toPoint());
        QVERIFY2(equator.blue() > equator.red() + 40, qPrintable(equator.name()));

        // Row 0 is the South: low in the South, high in the North, the North is drawn red.
        QList<float> northwards;
        for (int row = 0; row < rows; ++row)
            for (int column = 0; column < columns; ++column)
                northwards << static_cast<float>(row) / (rows - 1);
        {
            const leme::views::SceneChange change(view);
            view.albedoLayer()->setGrid(rows, columns, northwards);
        }
        const QImage tilted = nextFrame(view);
        const auto colourAt = [&](float latitudeDegrees) {
            const float b = latitudeDegrees * static_cast<float>(std::numbers::pi) / 180.0f;
            const QVector3D point(std::cos(b) * 0.98f, -0.2f * std::cos(b), std::sin(b));
            return tilted.pixelColor(view.projectToFrame(point, tilted.size()).toPoint());
        };
        const QColor north = colourAt(50.0f), south = colourAt(-50.0f);
        QVERIFY2(north.red() > north.blue() + 40, qPrintable(north.name()));
        QVERIFY2(south.blue() > south.red() + 40, qPrintable(south.name()));
    }

    void seenCellLayersShowOnlyTheirCells() {
        // Figs 6.51, 6.63: the cells the spacecraft sees, and those one sensor sees. Cells
        // 10 x 10 deg; the spacecraft sees the band of longitudes -20..20 deg, CSS3 (bit 3) only
        // its eastern half. Sun overhead at longitude 0: every cell there is lit.
        OrbitView view;
        view.setSunDirection(QVector3D(1.0f, -0.2f, 0.1f));
        view.setGmst(0.0);
        const int rows = 18;
        const int columns = 36;
        QList<float> reflectivity, sun;
        QList<quint16> visibility;
        for (int row = 0; row < rows; ++row) {
            for (int column = 0; column < columns; ++column) {
                const double longitude = -175.0 + 10.0 * column;  // cell centre, deg
                const double latitude = -85.0 + 10.0 * row;
                reflectivity << 0.9f;  // red where drawn
                sun << static_cast<float>(
                    std::max(0.0, std::cos(longitude * std::numbers::pi / 180) *
                                      std::cos(latitude * std::numbers::pi / 180)));
                quint16 flags = 0;
                if (std::abs(longitude) < 20.0 && std::abs(latitude) < 40.0) {
                    flags = AlbedoLayerEntity::kSeenBySpacecraft;
                    if (longitude > 0.0) flags |= 1u << (1 + 2);
                }
                visibility << flags;
            }
        }
        const QImage plain = showAndCapture(view, kFrameSize);
        QVERIFY(!plain.isNull());
        AlbedoLayerEntity* layer = view.albedoLayer();
        {
            const leme::views::SceneChange change(view);
            layer->setGrid(rows, columns, reflectivity);
            layer->setCellState(sun, visibility);
            layer->setOpacity(0.9f);
        }
        view.showAlbedoLayer(AlbedoLayerEntity::Layer::SeenBySpacecraft);
        QImage frame = nextFrame(view);
        saveFrame(frame, QStringLiteral("view-orbit-seen-cells.png"));
        // On the surface (radius 1) at latitude 15 deg (clear of the spacecraft marker over
        // 0, 0): longitude -5 and +5 deg are seen, -60 deg not.
        const auto at = [&view, &frame](double longitudeDegrees) {
            const double l = longitudeDegrees * std::numbers::pi / 180;
            const double b = 15.0 * std::numbers::pi / 180;
            return view
                .projectToFrame(QVector3D(static_cast<float>(std::cos(b) * std::cos(l)),
                                          static_cast<float>(std::cos(b) * std::sin(l)),
                                          static_cast<float>(std::sin(b))),
                                frame.size())
                .toPoint();
        };
        const auto isRed = [](const QColor& c) {
            return c.red() > c.blue() + 80 && c.red() > c.green() + 40;
        };
        QVERIFY2(isRed(frame.pixelColor(at(-5))), qPrintable(frame.pixelColor(at(-5)).name()));
        QVERIFY2(isRed(frame.pixelColor(at(5))), qPrintable(frame.pixelColor(at(5)).name()));
        QVERIFY(nearColour(frame.pixelColor(at(-60)), plain.pixelColor(at(-60)), 10));

        view.showAlbedoLayer(AlbedoLayerEntity::Layer::SeenBySensor, 2);  // CSS3
        frame = nextFrame(view);
        saveFrame(frame, QStringLiteral("view-orbit-css3-cells.png"));
        QVERIFY(isRed(frame.pixelColor(at(5))));
        QVERIFY(nearColour(frame.pixelColor(at(-5)), plain.pixelColor(at(-5)), 10));
    }

    void orbitIsATube() {
        OrbitView view;
        // Shown, as in the other cases: Qt 3D 6.4 hands a Qt3DWindow's root entity to its aspect
        // engine when the window is first shown, and a window deleted without ever being shown
        // never deletes its scene (every node of it is a leak in the asan-ubsan build).
        view.resize(kFrameSize);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view, 10000));
        const QList<QVector3D> orbit = baselineOrbit(240);
        view.setOrbit(orbit);
        // Six faces of two triangles along each of the 240 segments.
        QCOMPARE(view.orbitTriangleCount(), 240 * 6 * 2);
    }
};

QTEST_MAIN(OrbitViewTest)
#include "test_orbit_view.moc"
