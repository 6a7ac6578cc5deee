#include <QTest>

#include "widget_test_support.h"
#include "widgets/knob_widget.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

class KnobWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void setValueWrapsAndDoesNotEmit() {
        KnobWidget knob;
        Recorder<double> changes;
        connect(&knob, &KnobWidget::valueChanged, [&](double v) { changes(v); });
        knob.setRange(0.0, 360.0);
        knob.setValue(123.25);
        QCOMPARE(knob.value(), 123.25);
        knob.setValue(370.0);
        QCOMPARE(knob.value(), 10.0);
        knob.setValue(-90.0);
        QCOMPARE(knob.value(), 270.0);
        knob.setValue(360.0);
        QCOMPARE(knob.value(), 0.0);
        knob.setWrapping(false);
        knob.setValue(400.0);
        QCOMPARE(knob.value(), 360.0);
        QCOMPARE(changes.count, 0);
    }

    void draggingClockwiseAcrossTheTopWrapsAround() {
        KnobWidget knob;
        knob.setRange(0.0, 360.0);
        QVERIFY(test::showForTest(knob, {160, 170}));
        knob.setValue(350.0);
        Recorder<double> changes;
        int finished = 0;
        connect(&knob, &KnobWidget::valueChanged, [&](double v) { changes(v); });
        connect(&knob, &KnobWidget::editingFinished, [&] { ++finished; });
        // From the pointer at 350° clockwise to 10°: two moves of 10°.
        QTest::mousePress(&knob, Qt::LeftButton, Qt::NoModifier, knob.pointAt(350.0).toPoint());
        QTest::mouseMove(&knob, knob.pointAt(0.0).toPoint());
        QTest::mouseMove(&knob, knob.pointAt(10.0).toPoint());
        QTest::mouseRelease(&knob, Qt::LeftButton, Qt::NoModifier, knob.pointAt(10.0).toPoint());
        QCOMPARE(changes.count, 2);
        QCOMPARE(finished, 1);
        // Pixel rounding of the mouse positions: within a degree.
        QVERIFY2(std::abs(knob.value() - 10.0) < 1.0, qPrintable(QString::number(knob.value())));
        QCOMPARE(changes.last, knob.value());
    }

    void setValueIsIgnoredWhileDragging() {
        KnobWidget knob;
        QVERIFY(test::showForTest(knob, {160, 170}));
        knob.setValue(90.0);
        QTest::mousePress(&knob, Qt::LeftButton, Qt::NoModifier, knob.pointAt(90.0).toPoint());
        knob.setValue(200.0);
        QCOMPARE(knob.value(), 90.0);
        QTest::mouseRelease(&knob, Qt::LeftButton, Qt::NoModifier, knob.pointAt(90.0).toPoint());
        knob.setValue(200.0);
        QCOMPARE(knob.value(), 200.0);
    }

    void counterClockwiseDecreasesAndClampsWithoutWrapping() {
        KnobWidget knob;
        knob.setRange(-100.0, 100.0);
        knob.setWrapping(false);
        QVERIFY(test::showForTest(knob, {160, 170}));
        knob.setValue(-95.0);
        const double start = knob.pointerAngle(-95.0);
        QTest::mousePress(&knob, Qt::LeftButton, Qt::NoModifier, knob.pointAt(start).toPoint());
        QTest::mouseMove(&knob, knob.pointAt(start - 20.0).toPoint());
        QTest::mouseRelease(&knob, Qt::LeftButton, Qt::NoModifier,
                            knob.pointAt(start - 20.0).toPoint());
        QCOMPARE(knob.value(), -100.0);
    }

    void wheelStepsAndShiftGivesFineSteps() {
        KnobWidget knob;
        knob.setRange(0.0, 360.0);
        knob.setSingleStep(1.0);
        knob.setValue(359.5);
        QVERIFY(test::showForTest(knob, {160, 170}));
        Recorder<double> changes;
        connect(&knob, &KnobWidget::valueChanged, [&](double v) { changes(v); });
        const QPointF centre(80, 70);
        test::turnWheel(&knob, centre, 1);
        QCOMPARE(knob.value(), 0.5);  // wrapped
        test::turnWheel(&knob, centre, -2, Qt::ShiftModifier);
        QVERIFY(std::abs(knob.value() - 0.3) < 1e-12);
        QCOMPARE(changes.count, 2);
        QTest::keyClick(&knob, Qt::Key_Down);
        QVERIFY(std::abs(knob.value() - 359.3) < 1e-9);
    }

    void wrappingDialsPointFromZeroAtTwelve() {
        KnobWidget knob;
        knob.setRange(-180.0, 180.0);
        QCOMPARE(knob.pointerAngle(45.0), 45.0);
        QCOMPARE(knob.pointerAngle(-90.0), 270.0);
        knob.setRange(0.0, 360.0);
        QCOMPARE(knob.pointerAngle(45.0), 45.0);
        knob.setWrapping(false);
        QCOMPARE(knob.pointerAngle(0.0), -150.0);  // a bounded dial sweeps 300° from 7 o'clock
        QCOMPARE(knob.pointerAngle(360.0), 150.0);
    }

    void rendersADial() {
        KnobWidget knob;
        knob.setRange(-180.0, 180.0);
        knob.setValue(45.0);
        QVERIFY(test::showForTest(knob, {160, 170}));
        QVERIFY(test::distinctColours(test::saveScreenshot(knob, QStringLiteral("knob"))) > 30);
    }
};

LEME_WIDGET_TEST(KnobWidgetTest);
#include "test_knob_widget.moc"
