// The attitude view renders under Xvfb with Mesa: not blank, its panel where setPanel puts it,
// and a shadowed sensor's Sun line drawn in the shadow style; the cameras from the Sun and from a
// sensor (Fig 6.10); a body mesh in place of the cubes; a scripted drag on a wing handle
// (Fig 6.11) that reports the dragged amount snapped to the grid.

#include <QApplication>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QThreadPool>
#include <QWheelEvent>
#include <Qt3DRender/QCamera>
#include <cmath>

#include "view_test_support.h"
#include "views/3d/attitude_view.h"

using leme::views::AttitudeView;
using leme::views::MeshLoader;
using leme::views::PanelEditor;
using leme::views::SunSensorEntity;
using namespace leme::views::test;

namespace {

const QSize kFrameSize(800, 600);

bool isPanelBlue(const QColor& colour) {
    return colour.blue() > colour.red() + 40 && colour.blue() > colour.green() + 20;
}

// The payload cube's gold (attitude_view.cpp), lit or in shade.
bool isPayloadGold(const QColor& colour) {
    return colour.red() > colour.blue() + 50 && colour.green() > colour.blue() + 30;
}

// Where a body-frame point of the view lands in its 3D window (logical pixels, as the mouse).
QPoint inWindow(const AttitudeView& view, const QVector3D& body) {
    return view.projectToFrame(view.bodyToWorld(body), view.surfaceWidget()->size()).toPoint();
}

}  // namespace

class AttitudeViewTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        const QString problem = openGlProblem();
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void rendersTheSpacecraft() {
        AttitudeView view;
        view.setAttitude(0.0, 0.0, 0.2588, 0.9659);  // 30 deg about Z: body axes off the frame
        view.setSunDirection(QVector3D(0.3f, -0.45f, 0.85f));
        view.setDeterminedSun(QVector3D(0.2f, -0.55f, 0.8f));
        view.setSensorShadowed(2, true);
        view.setSensorMask(0, 0, -0.8, 0.8, 0.2, 1.2, true);
        view.setSensorMask(2, 1, 2.5, -2.5, 0.0, 0.9, true);  // wraps through 180 deg
        view.setPanel(0, 0.5, 0.7, 1.0, 1.5, 1);
        view.setPanel(1, 0.5, 0.7, 1.0, 1.5, -1);
        const QImage frame = showAndCapture(view, kFrameSize);
        QVERIFY2(!frame.isNull(), "no frame rendered (no OpenGL?)");
        saveFrame(frame, QStringLiteral("view-attitude.png"));
        const int drawn = countPixelsDifferentFrom(frame, view.clearColour(), 2);
        QVERIFY2(drawn > frame.width() * frame.height() / 20,
                 qPrintable(QStringLiteral("only %1 pixels drawn").arg(drawn)));
        QVERIFY(countPixels(frame, AttitudeView::kSimulatedSunColour, 60) > 0);
    }

    void panelFollowsSetPanel() {
        AttitudeView view;
        view.setSunDirection(QVector3D(0.0f, 0.0f, -1.0f));
        view.setPanel(0, 0.0, 0.7, 1.0, 1.5, 1);
        QImage frame = showAndCapture(view, kFrameSize);
        QVERIFY(!frame.isNull());
        // A point of the wing away from its normal arrow: the middle of its upper half.
        const auto wingPoint = [&view](const leme::views::PanelPlacement& placement) {
            return view.bodyToWorld(placement.centre() + 0.25f *
                                                             static_cast<float>(placement.height) *
                                                             placement.heightAxis());
        };
        const QPointF before = view.projectToFrame(wingPoint(view.panel(0)), frame.size());
        QVERIFY(isPanelBlue(frame.pixelColor(before.toPoint())));

        // Out along +Y and turned: the old spot empties, the new one is the wing.
        view.setPanel(0, 0.4, 1.9, 0.8, 1.2, 1);
        QCOMPARE(view.panel(0).offset, 1.9);
        frame = nextFrame(view);
        saveFrame(frame, QStringLiteral("view-attitude-panel-moved.png"));
        QVERIFY(!isPanelBlue(frame.pixelColor(before.toPoint())));
        const QPointF after = view.projectToFrame(wingPoint(view.panel(0)), frame.size());
        QVERIFY(isPanelBlue(frame.pixelColor(after.toPoint())));
    }

    void shadowedSensorChangesItsSunLine() {
        AttitudeView view;
        // The Sun straight above: CSS1's line rises from its +X+Y+Z vertex, clear of the body;
        // we look above the end of CSS2's line, which rises along the same edge.
        view.setSunDirection(QVector3D(0.0f, 0.0f, 1.0f));
        QImage frame = showAndCapture(view, kFrameSize);
        QVERIFY(!frame.isNull());
        const SunSensorEntity& css1 = view.sensor(0);
        const QVector3D start = css1.position() + QVector3D(0.0f, 0.0f, 0.75f);
        const QVector3D end =
            css1.position() + QVector3D(0.0f, 0.0f, SunSensorEntity::kSunLineLength);
        const QLineF line(view.projectToFrame(view.bodyToWorld(start), frame.size()),
                          view.projectToFrame(view.bodyToWorld(end), frame.size()));
        const int litBefore = countPixelsNear(frame, line, 2.5, SunSensorEntity::kLitLineColour, 8);
        QVERIFY2(litBefore > 20, qPrintable(QStringLiteral("lit line: %1 pixels").arg(litBefore)));

        view.setSensorShadowed(0, true);
        QVERIFY(view.sensor(0).shadowed());
        frame = nextFrame(view);
        saveFrame(frame, QStringLiteral("view-attitude-shadowed.png"));
        const int litAfter = countPixelsNear(frame, line, 2.5, SunSensorEntity::kLitLineColour, 8);
        const int shadowAfter =
            countPixelsNear(frame, line, 2.5, SunSensorEntity::kShadowedLineColour, 8);
        QVERIFY2(litAfter < litBefore / 5,
                 qPrintable(QStringLiteral("lit pixels %1 -> %2").arg(litBefore).arg(litAfter)));
        QVERIFY2(shadowAfter >= 5,
                 qPrintable(QStringLiteral("dashed: %1 pixels").arg(shadowAfter)));
    }

    void cameraFromTheSunAndFromASensor() {
        AttitudeView view;
        const QVector3D sun = QVector3D(-1.0f, 1.0f, 0.3f).normalized();  // Fig 6.9-a: -X+Y
        view.setSunDirection(sun);
        view.setCameraMode(AttitudeView::CameraMode::Sun);
        QImage frame = showAndCapture(view, kFrameSize);
        QVERIFY(!frame.isNull());
        saveFrame(frame, QStringLiteral("view-attitude-from-sun.png"));
        // From the Sun the camera looks down the Sun line at the body centre: the centre of the
        // frame is the spacecraft, and the Sun arrow (towards the camera) ends there.
        const QVector3D position = view.camera()->position();
        QVERIFY((position.normalized() - view.bodyToWorld(sun)).length() < 1e-4f);
        const QPoint centre(frame.width() / 2, frame.height() / 2);
        QVERIFY(!nearColour(frame.pixelColor(centre), view.clearColour(), 10));

        // From CSS1 (+X+Y+Z vertex) along its Sun line: a wide SAG1 in the plane x = 0 (angle 0)
        // crosses that line at y = 1.0 m, z = 0.65 m, so the wing fills the middle of the
        // sensor's sky, as the -Y wing hides the Sun from CSS6 in Fig 6.10-a.
        view.setPanel(0, 0.0, 0.2, 2.0, 3.0, 1);
        view.setCameraMode(AttitudeView::CameraMode::Sensor, 0);
        frame = nextFrame(view);
        saveFrame(frame, QStringLiteral("view-attitude-from-css1.png"));
        QVERIFY((view.camera()->position() - view.bodyToWorld(view.sensor(0).position())).length() <
                0.1f);  // just off the sensor plane
        int blue = 0;
        for (int y = -20; y < 20; ++y)
            for (int x = -20; x < 20; ++x)
                if (isPanelBlue(frame.pixelColor(centre + QPoint(x, y)))) ++blue;
        QVERIFY2(blue > 40 * 40 / 2, qPrintable(QString::number(blue)));
        view.setCameraMode(AttitudeView::CameraMode::Free);
        QCOMPARE(view.camera()->fieldOfView(), AttitudeView::kDefaultFieldOfView);
    }

    // The view's own mouse control (camera_controller.h): a right-button drag orbits about the
    // view centre (the distance to it is kept, the picture changes), a wheel notch takes a tenth
    // of the distance, and a camera tied to the Sun ignores the mouse.
    void mouseOrbitsAndZoomsTheFreeCamera() {
        AttitudeView view;
        const QImage before = showAndCapture(view, kFrameSize);
        QVERIFY(!before.isNull());
        QWidget* surface = view.surfaceWidget();
        const QVector3D centre = view.camera()->viewCenter();
        const QVector3D start = view.camera()->position();
        const float distance = (start - centre).length();
        const QPoint from(surface->width() / 2, surface->height() / 2);
        QTest::mousePress(surface, Qt::RightButton, {}, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(surface->height() / 4, 0)),
                         surface->mapToGlobal(QPointF(from + QPoint(surface->height() / 4, 0))),
                         Qt::NoButton, Qt::RightButton, Qt::NoModifier);
        QApplication::sendEvent(surface, &move);
        QTest::mouseRelease(surface, Qt::RightButton, {}, from + QPoint(surface->height() / 4, 0));
        const QVector3D orbited = view.camera()->position();
        QVERIFY((orbited - start).length() > 0.5f);
        QCOMPARE(view.camera()->viewCenter(), centre);
        QVERIFY(std::abs((orbited - centre).length() - distance) < 1e-3f);
        const QImage after = nextFrame(view);
        QVERIFY(pixelsThatDiffer(before, after, after.rect()) >
                after.width() * after.height() / 50);

        QWheelEvent wheel(QPointF(from), surface->mapToGlobal(QPointF(from)), QPoint(),
                          QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(surface, &wheel);
        QVERIFY(std::abs((view.camera()->position() - centre).length() - 0.9f * distance) < 1e-3f);

        view.setCameraMode(AttitudeView::CameraMode::Sun);
        const QVector3D tied = view.camera()->position();
        QApplication::sendEvent(surface, &wheel);
        QCOMPARE(view.camera()->position(), tied);
    }

    void bodyMeshReplacesTheCubes() {
        AttitudeView view;
        QImage frame = showAndCapture(view, kFrameSize);
        QVERIFY(!frame.isNull());
        // A corner of the payload cube ([-0.3, 0.3]^2 x [0.5, 1.1]) the OBJ's mast leaves empty.
        const QVector3D corner(0.25f, 0.25f, 1.05f);
        QVERIFY(isPayloadGold(frame.pixelColor(
            view.projectToFrame(view.bodyToWorld(corner), frame.size()).toPoint())));
        QVERIFY(!view.setBodyMesh(MeshLoader::load(QStringLiteral("/nonexistent/body.stl"))));
        QVERIFY(view.bodyMeshError().contains(QStringLiteral("body.stl")));
        QVERIFY(!view.showsBodyMesh());

        QSignalSpy loaded(&view, &AttitudeView::bodyMeshLoaded);
        view.loadBodyMesh(QStringLiteral(LEME_RESOURCE_DIR "/meshes/spacecraft_bus.obj"), 1.0f,
                          QVector3D());
        // Not on Qt's global pool, where Qt's own painting waits for its image work.
        QCOMPARE(QThreadPool::globalInstance()->activeThreadCount(), 0);
        QVERIFY(loaded.wait(10000));
        QVERIFY(loaded.front().front().toBool());
        QVERIFY(view.showsBodyMesh());
        frame = nextFrame(view);
        saveFrame(frame, QStringLiteral("view-attitude-mesh.png"));
        QVERIFY(!isPayloadGold(frame.pixelColor(
            view.projectToFrame(view.bodyToWorld(corner), frame.size()).toPoint())));
        const QPoint platform =
            view.projectToFrame(view.bodyToWorld(QVector3D(0.5f, 0.0f, 0.0f)), frame.size())
                .toPoint();
        QVERIFY(!nearColour(frame.pixelColor(platform), view.clearColour(), 10));
    }

    void draggingAWidthHandleSnapsToTheGrid() {
        AttitudeView view;
        view.setPanel(0, 0.0, 0.7, 1.0, 1.5, 1);
        QVERIFY(!showAndCapture(view, kFrameSize).isNull());
        view.setEditMode(true);
        view.panelEditor()->setGridStep(0.25);
        QSignalSpy edited(&view, &AttitudeView::panelEdited);
        QSignalSpy dragged(view.panelEditor(), &PanelEditor::dragged);

        // SAG1's outer edge (y = offset + width = 1.7 m) dragged 0.55 m out along +Y: the width
        // becomes 1.55 m, on a 0.25 m grid 1.5 m (a pixel of rounding is 0.01 m here).
        const QVector3D handle =
            view.panelEditor()->handlePosition(0, PanelEditor::Dimension::Width);
        QVERIFY((handle - QVector3D(0.0f, 1.7f, 0.0f)).length() < 1e-5f);
        const QPoint from = inWindow(view, handle);
        const QPoint to = inWindow(view, handle + QVector3D(0.0f, 0.55f, 0.0f));
        QTest::mousePress(view.surfaceWidget(), Qt::LeftButton, {}, from);
        QVERIFY(view.panelEditor()->dragging());
        QTest::mouseMove(view.surfaceWidget(), (from + to) / 2);
        QTest::mouseMove(view.surfaceWidget(), to);
        QVERIFY(!dragged.isEmpty());
        QVERIFY2(view.statusLabel()->text().contains(QStringLiteral("1.500")),
                 qPrintable(view.statusLabel()->text()));
        QTest::mouseRelease(view.surfaceWidget(), Qt::LeftButton, {}, to);
        QCOMPARE(edited.size(), 1);
        QCOMPARE(edited.front().at(0).value<std::size_t>(), std::size_t{0});
        QCOMPARE(edited.front().at(1).value<PanelEditor::Dimension>(),
                 PanelEditor::Dimension::Width);
        QCOMPARE(edited.front().at(2).toDouble(), 1.5);
        // The wing shows the edit until the model's geometry arrives.
        QCOMPARE(view.panel(0).width, 1.5);
        view.setPanel(0, 0.1, 0.7, 1.0, 1.5, 1);  // a frame before the model stepped
        QCOMPARE(view.panel(0).width, 1.5);
        QCOMPARE(view.panel(0).angle, 0.1);
        view.setPanel(0, 0.1, 0.7, 1.5, 1.5, 1);  // the model took it
        QCOMPARE(view.panel(0).width, 1.5);
        const QImage frame = nextFrame(view);
        saveFrame(frame, QStringLiteral("view-attitude-edit.png"));
        QVERIFY(countPixels(frame, PanelEditor::kHandleColour, 12) > 20);

        // Away from every handle the press is the camera's.
        QTest::mousePress(view.surfaceWidget(), Qt::LeftButton, {}, QPoint(5, 5));
        QVERIFY(!view.panelEditor()->dragging());
        QTest::mouseRelease(view.surfaceWidget(), Qt::LeftButton, {}, QPoint(5, 5));
        QCOMPARE(edited.size(), 1);
    }

    void heightHandleMovesAlongTheTurnedWing() {
        AttitudeView view;
        view.setPanel(1, 0.6, 0.7, 1.0, 1.5, -1);  // SAG2 on -Y, turned 0.6 rad
        QVERIFY(!showAndCapture(view, kFrameSize).isNull());
        view.setEditMode(true);
        view.panelEditor()->setGridStep(0.1);
        // A handle 0.33 m further along the turned height axis: height 1.5 + 2 x 0.33 -> 2.2.
        const leme::views::PanelPlacement& wing = view.panel(1);
        const QVector3D handle =
            view.panelEditor()->handlePosition(1, PanelEditor::Dimension::Height);
        QCOMPARE(view.panelEditor()->valueAt(wing, PanelEditor::Dimension::Height,
                                             handle + 0.33f * wing.heightAxis()),
                 2.2);
        QSignalSpy edited(&view, &AttitudeView::panelEdited);
        const QPoint from = inWindow(view, handle);
        const QPoint to = inWindow(view, handle + 0.33f * wing.heightAxis());
        QTest::mousePress(view.surfaceWidget(), Qt::LeftButton, {}, from);
        QTest::mouseMove(view.surfaceWidget(), to);
        QTest::mouseRelease(view.surfaceWidget(), Qt::LeftButton, {}, to);
        QCOMPARE(edited.size(), 1);
        QCOMPARE(edited.front().at(1).value<PanelEditor::Dimension>(),
                 PanelEditor::Dimension::Height);
        QVERIFY(std::abs(edited.front().at(2).toDouble() - 2.2) < 1e-9);
    }
};

QTEST_MAIN(AttitudeViewTest)
#include "test_attitude_view.moc"
