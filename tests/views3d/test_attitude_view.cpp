// The attitude view renders under Xvfb with Mesa: not blank, its panel where setPanel puts it,
// and a shadowed sensor's Sun line drawn in the shadow style.

#include <QTest>

#include "view_test_support.h"
#include "views/3d/attitude_view.h"

using leme::views::AttitudeView;
using leme::views::SunSensorEntity;
using namespace leme::views::test;

namespace {

const QSize kFrameSize(800, 600);

bool isPanelBlue(const QColor& colour) {
    return colour.blue() > colour.red() + 40 && colour.blue() > colour.green() + 20;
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
};

QTEST_MAIN(AttitudeViewTest)
#include "test_attitude_view.moc"
