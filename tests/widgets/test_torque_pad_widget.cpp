#include <QTest>

#include "widget_test_support.h"
#include "widgets/torque_pad_widget.h"
#include "widgets/vector_math.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

class TorquePadWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void setValueDoesNotEmit() {
        TorquePadWidget pad;
        Recorder<Vec3> changes;
        connect(&pad, &TorquePadWidget::valueChanged, [&](const Vec3& v) { changes(v); });
        pad.setValue({1e-3, -2e-3, 3e-3});
        QCOMPARE(pad.value(), (Vec3{1e-3, -2e-3, 3e-3}));
        QCOMPARE(changes.count, 0);
    }

    void dragRightPushesAboutXAndReleaseReturnsToZero() {
        TorquePadWidget pad;
        pad.setMaxTorque(0.02);
        QVERIFY(test::showForTest(pad, {320, 320}));
        Recorder<Vec3> changes;
        connect(&pad, &TorquePadWidget::valueChanged, [&](const Vec3& v) { changes(v); });
        const QPointF centre = pad.padArea().center();
        const double radius = 0.5 * pad.padArea().width();
        QTest::mousePress(&pad, Qt::LeftButton, Qt::NoModifier, centre.toPoint());
        const int afterPress = changes.count;  // 0 or 1: the pixel may miss the exact centre
        QVERIFY(afterPress <= 1 && norm(pad.value()) < 0.02 * 2.0 / radius);
        QTest::mouseMove(&pad, (centre + QPointF(0.5 * radius, 0)).toPoint());
        QCOMPARE(changes.count, afterPress + 1);
        QVERIFY(std::abs(changes.last[0] - 0.01) < 0.02 * 2.0 / radius);
        QVERIFY(std::abs(changes.last[1]) < 0.02 * 2.0 / radius);
        QTest::mouseMove(&pad, (centre + QPointF(0, -3.0 * radius)).toPoint());  // beyond the rim
        QVERIFY(std::abs(pad.value()[1] - 0.02) < 1e-4);
        QTest::mouseRelease(&pad, Qt::LeftButton, Qt::NoModifier, centre.toPoint());
        QCOMPARE(changes.count, afterPress + 3);
        QCOMPARE(changes.last, (Vec3{0, 0, 0}));
    }

    void setValueIsIgnoredWhileDragging() {
        TorquePadWidget pad;
        QVERIFY(test::showForTest(pad, {320, 320}));
        const QPointF centre = pad.padArea().center();
        QTest::mousePress(&pad, Qt::LeftButton, Qt::NoModifier,
                          (centre + QPointF(30, 0)).toPoint());
        const Vec3 pushed = pad.value();
        pad.setValue({0.0, 0.0, 0.005});
        QCOMPARE(pad.value(), pushed);
        QTest::mouseRelease(&pad, Qt::LeftButton, Qt::NoModifier,
                            (centre + QPointF(30, 0)).toPoint());
        QCOMPARE(pad.value(), (Vec3{0, 0, 0}));
    }

    void latchedTorqueStaysAfterRelease() {
        TorquePadWidget pad;
        pad.setLatched(true);
        QVERIFY(test::showForTest(pad, {320, 320}));
        const QPointF centre = pad.padArea().center();
        test::drag(&pad, centre, centre + QPointF(-40, 0));
        QVERIFY(pad.value()[0] < 0.0);
        // The third axis: up in the bar is +Z, and the in-plane torque stays.
        const QRectF bar = pad.thirdAxisArea();
        test::drag(&pad, bar.center(), bar.center() + QPointF(0, -0.25 * bar.height()));
        QVERIFY(std::abs(pad.value()[2] - 0.5 * pad.maxTorque()) < 0.02 * pad.maxTorque());
        QVERIFY(pad.value()[0] < 0.0);
        Recorder<Vec3> changes;
        connect(&pad, &TorquePadWidget::valueChanged, [&](const Vec3& v) { changes(v); });
        pad.setLatched(false);
        QVERIFY(pad.value() != (Vec3{0, 0, 0}));  // unlatching by API changes nothing...
        QTest::mouseClick(pad.findChild<QWidget*>("latch"), Qt::LeftButton);
        QTest::mouseClick(pad.findChild<QWidget*>("latch"), Qt::LeftButton);
        QCOMPARE(pad.value(), (Vec3{0, 0, 0}));  // ...unticking the box by hand lets go
        QCOMPARE(changes.count, 1);
    }

    void renders() {
        TorquePadWidget pad;
        pad.setValue({0.004, 0.006, -0.003});
        QVERIFY(test::showForTest(pad, {320, 320}));
        QVERIFY(test::distinctColours(test::saveScreenshot(pad, QStringLiteral("torque-pad"))) >
                30);
    }
};

LEME_WIDGET_TEST(TorquePadWidgetTest);
#include "test_torque_pad_widget.moc"
