// The orbit view renders under Xvfb with Mesa: not blank, the Earth, the spacecraft and the Sun
// where their positions put them, the Earth turning with the sidereal angle, the albedo layer.

#include <QTest>
#include <cmath>
#include <numbers>

#include "view_test_support.h"
#include "views/3d/orbit_view.h"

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

int pixelsThatDiffer(const QImage& a, const QImage& b, const QRect& area) {
    int count = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
            if (!nearColour(a.pixelColor(x, y), b.pixelColor(x, y), 10)) ++count;
    return count;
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
        view.albedoLayer()->setGrid(rows, columns, reflectivity);
        view.albedoLayer()->setOpacity(0.8f);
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
    }
};

QTEST_MAIN(OrbitViewTest)
#include "test_orbit_view.moc"
