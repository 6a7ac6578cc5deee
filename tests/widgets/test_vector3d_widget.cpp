#include <QDoubleSpinBox>
#include <QTest>

#include "widget_test_support.h"
#include "widgets/vector3d_widget.h"
#include "widgets/vector_math.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

class Vector3DWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void setValueRoundTripsExactlyAndDoesNotEmit() {
        Vector3DWidget widget;
        Recorder<Vec3> changes;
        connect(&widget, &Vector3DWidget::valueChanged, [&](const Vec3& v) { changes(v); });
        const Vec3 sun{-1.0606601717798212e11, 1.0606601717798212e11, 0.0};
        widget.setScale(1.5e11, QStringLiteral("m"));
        widget.setValue(sun);
        QCOMPARE(widget.value(), sun);
        QCOMPARE(widget.magnitude(), norm(sun) / 1.5e11);
        QCOMPARE(changes.count, 0);
        QCOMPARE(widget.findChild<QDoubleSpinBox*>("azimuth")->value(), 135.0);
        QCOMPARE(widget.findChild<QDoubleSpinBox*>("elevation")->value(), 0.0);
    }

    void scaleMultipliesTheUnitDirection() {
        Vector3DWidget widget;
        widget.setValue({0.0, 0.0, 2.0});
        widget.setScale(1.5e11, QStringLiteral("m"));
        QCOMPARE(widget.value()[2], 3.0e11);  // magnitude 2 x scale
        QCOMPARE(widget.direction(), (Vec3{0.0, 0.0, 1.0}));
    }

    void draggingTheTipRightwardsTurnsTheDirectionTowardsTheViewRight() {
        Vector3DWidget widget;
        QVERIFY(test::showForTest(widget, {300, 380}));
        Recorder<Vec3> changes;
        int finished = 0;
        connect(&widget, &Vector3DWidget::valueChanged, [&](const Vec3& v) { changes(v); });
        connect(&widget, &Vector3DWidget::editingFinished, [&] { ++finished; });
        const Vec3 towardCamera = widget.view().towardCamera();
        widget.setValue(towardCamera);  // the tip at the centre of the disc
        const QPointF tip = widget.tipPosition();
        const double radius =
            0.5 * std::min(widget.sphereArea().width(), widget.sphereArea().height());

        test::drag(&widget, tip, tip + QPointF(0.5 * radius, 0.0));
        QCOMPARE(changes.count, 1);  // one move, one emission; the press on the tip changes nothing
        QCOMPARE(finished, 1);
        const Vec3 direction = normalized(changes.last);
        QVERIFY(dot(direction, widget.view().right()) > 0.45);
        QVERIFY(std::abs(dot(direction, widget.view().up())) < 0.02);
        QVERIFY(std::abs(norm(changes.last) - 1.0) < 1e-12);  // the magnitude is kept
        QCOMPARE(widget.value(), changes.last);
    }

    void setValueIsIgnoredWhileDragging() {
        Vector3DWidget widget;
        QVERIFY(test::showForTest(widget, {300, 380}));
        widget.setValue(widget.view().towardCamera());
        const QPointF tip = widget.tipPosition();
        QTest::mousePress(&widget, Qt::LeftButton, Qt::NoModifier, tip.toPoint());
        QTest::mouseMove(&widget, (tip + QPointF(0, -30)).toPoint());
        QVERIFY(widget.isDragging());
        const Vec3 dragged = widget.value();
        widget.setValue({0.0, 0.0, -5.0});
        QCOMPARE(widget.value(), dragged);
        QTest::mouseRelease(&widget, Qt::LeftButton, Qt::NoModifier,
                            (tip + QPointF(0, -30)).toPoint());
        QVERIFY(dot(normalized(dragged), widget.view().up()) > 0.1);  // upwards on screen
        widget.setValue({0.0, 0.0, -5.0});
        QCOMPARE(widget.value(), (Vec3{0.0, 0.0, -5.0}));
    }

    void rightDragTurnsTheViewNotTheValue() {
        Vector3DWidget widget;
        QVERIFY(test::showForTest(widget, {300, 380}));
        Recorder<Vec3> changes;
        connect(&widget, &Vector3DWidget::valueChanged, [&](const Vec3& v) { changes(v); });
        const double azimuth = widget.view().azimuthDegrees();
        const QPointF centre = widget.sphereArea().center();
        test::drag(&widget, centre, centre + QPointF(40, 0), 2, Qt::RightButton);
        QCOMPARE(widget.view().azimuthDegrees(), azimuth - 20.0);
        QCOMPARE(changes.count, 0);
        QCOMPARE(widget.value(), (Vec3{1.0, 0.0, 0.0}));
    }

    void clickingTheSpherePointsTheArrowThere() {
        Vector3DWidget widget;
        QVERIFY(test::showForTest(widget, {300, 380}));
        Recorder<Vec3> changes;
        connect(&widget, &Vector3DWidget::valueChanged, [&](const Vec3& v) { changes(v); });
        QTest::mouseClick(&widget, Qt::LeftButton, Qt::NoModifier,
                          widget.sphereArea().center().toPoint());
        QCOMPARE(changes.count, 1);
        QVERIFY(dot(widget.direction(), widget.view().towardCamera()) > 0.999);
    }

    void exactFieldsSetAzimuthElevationAndMagnitude() {
        Vector3DWidget widget;
        widget.setScale(1.5e11, QStringLiteral("m"));
        Recorder<Vec3> changes;
        connect(&widget, &Vector3DWidget::valueChanged, [&](const Vec3& v) { changes(v); });
        widget.findChild<QDoubleSpinBox*>("elevation")->setValue(30.0);
        widget.findChild<QDoubleSpinBox*>("azimuth")->setValue(90.0);
        QCOMPARE(changes.count, 2);
        const Vec3 v = widget.value();
        QVERIFY(std::abs(v[0]) < 1.0);
        QVERIFY(std::abs(v[1] - 1.5e11 * std::cos(radians(30.0))) < 1.0);
        QVERIFY(std::abs(v[2] - 1.5e11 * 0.5) < 1.0);

        // Typed as a user would, committed with Enter.
        auto* magnitude = widget.findChild<QDoubleSpinBox*>("magnitude");
        magnitude->selectAll();
        QTest::keyClicks(magnitude, "2");
        QTest::keyClick(magnitude, Qt::Key_Return);
        QCOMPARE(changes.count, 3);
        QVERIFY(std::abs(norm(widget.value()) - 3.0e11) < 1.0);
    }

    void rendersASphere() {
        Vector3DWidget widget;
        widget.setFrameLabels({"X_J", "Y_J", "Z_J"}, QStringLiteral("J2000"));
        widget.setScale(1.5e11, QStringLiteral("m"));
        widget.setValue({-1.0e11, 1.0e11, 0.3e11});
        QVERIFY(test::showForTest(widget, {300, 380}));
        const QImage image = test::saveScreenshot(widget, QStringLiteral("vector3d"));
        QVERIFY(test::distinctColours(image) > 50);
    }
};

LEME_WIDGET_TEST(Vector3DWidgetTest);
#include "test_vector3d_widget.moc"
