#include <QDoubleSpinBox>
#include <QTest>

#include "widget_test_support.h"
#include "widgets/knob_widget.h"
#include "widgets/orbital_elements_widget.h"
#include "widgets/vector_math.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

namespace {

KeplerianElements sunSynchronous() {
    return {7078137.0, 0.0012, radians(98.2), radians(40.0), radians(90.0), radians(10.0)};
}

}  // namespace

class OrbitalElementsWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void keplerRelations() {
        QCOMPARE(trueAnomalyFromMean(1.0, 0.0), 1.0);
        QVERIFY(std::abs(trueAnomalyFromMean(std::numbers::pi, 0.5) - std::numbers::pi) < 1e-12);
        // e = 0.5, E = pi/2: M = pi/2 - 0.5, true anomaly = 2 atan(sqrt(3) tan(pi/4)) = 2 pi/3.
        QVERIFY(std::abs(trueAnomalyFromMean(std::numbers::pi / 2 - 0.5, 0.5) -
                         2.0 * std::numbers::pi / 3.0) < 1e-12);
        const KeplerianElements elements = sunSynchronous();
        QCOMPARE(KeplerianElements::fromArray(elements.toArray()), elements);
    }

    void setValueRoundTripsAndDoesNotEmit() {
        OrbitalElementsWidget widget;
        Recorder<KeplerianElements> changes;
        connect(&widget, &OrbitalElementsWidget::valueChanged,
                [&](const KeplerianElements& v) { changes(v); });
        widget.setValue(sunSynchronous());
        QCOMPARE(widget.value(), sunSynchronous());
        QCOMPARE(widget.findChild<QDoubleSpinBox*>("inclination")->value(), 98.2);
        QCOMPARE(widget.findChild<QDoubleSpinBox*>("semiMajorAxis")->value(), 7078.137);
        KeplerianElements outside = sunSynchronous();
        outside.rightAscensionOfAscendingNode = -radians(90.0);
        outside.eccentricity = 1.5;
        widget.setValue(outside);
        QVERIFY(std::abs(widget.value().rightAscensionOfAscendingNode - radians(270.0)) < 1e-12);
        QCOMPARE(widget.value().eccentricity, 0.99);
        QCOMPARE(changes.count, 0);
    }

    void eachElementHasAnExactField() {
        OrbitalElementsWidget widget;
        widget.setValue(sunSynchronous());
        Recorder<KeplerianElements> changes;
        connect(&widget, &OrbitalElementsWidget::valueChanged,
                [&](const KeplerianElements& v) { changes(v); });
        widget.findChild<QDoubleSpinBox*>("inclination")->setValue(51.6);
        KeplerianElements expected = sunSynchronous();
        expected.inclination = radians(51.6);
        QCOMPARE(changes.count, 1);
        QCOMPARE(widget.value(), expected);  // the other five keep their exact values
        widget.findChild<QDoubleSpinBox*>("semiMajorAxis")->setValue(42164.0);
        widget.findChild<QDoubleSpinBox*>("eccentricity")->setValue(0.1);
        widget.findChild<QDoubleSpinBox*>("raan")->setValue(120.0);
        widget.findChild<QDoubleSpinBox*>("argumentOfPerigee")->setValue(270.0);
        widget.findChild<QDoubleSpinBox*>("meanAnomaly")->setValue(180.0);
        QCOMPARE(changes.count, 6);
        const KeplerianElements typed = widget.value();
        QCOMPARE(typed.semiMajorAxis, 42164e3);
        QCOMPARE(typed.eccentricity, 0.1);
        QCOMPARE(typed.rightAscensionOfAscendingNode, radians(120.0));
        QCOMPARE(typed.argumentOfPerigee, radians(270.0));
        QCOMPARE(typed.meanAnomaly, radians(180.0));
        QCOMPARE(widget.meanAnomalyKnob()->value(), 180.0);
    }

    void wheelSetsTheEccentricity() {
        OrbitalElementsWidget widget;
        widget.setValue(sunSynchronous());
        QVERIFY(test::showForTest(widget, {440, 540}));
        const QPointF inside = widget.orbitArea().center() + QPointF(20, 20);
        test::turnWheel(&widget, inside, 2);
        QVERIFY(std::abs(widget.value().eccentricity - 0.0212) < 1e-12);
        test::turnWheel(&widget, inside, -1, Qt::ShiftModifier);
        QVERIFY(std::abs(widget.value().eccentricity - 0.0202) < 1e-12);
    }

    void draggingThePerigeeTurnsTheArgumentOfPerigee() {
        OrbitalElementsWidget widget;
        KeplerianElements elements = sunSynchronous();
        elements.eccentricity = 0.3;
        elements.rightAscensionOfAscendingNode = 0.0;
        elements.argumentOfPerigee = 0.0;
        widget.setValue(elements);
        QVERIFY(test::showForTest(widget, {440, 540}));
        Recorder<KeplerianElements> changes;
        connect(&widget, &OrbitalElementsWidget::valueChanged,
                [&](const KeplerianElements& v) { changes(v); });
        const QPointF focus = widget.focusPosition();
        const QPointF perigee = widget.perigeePosition();
        const double r = perigee.x() - focus.x();
        const QPointF turned =
            focus + QPointF(r * std::cos(radians(30.0)), -r * std::sin(radians(30.0)));
        test::drag(&widget, perigee, turned);
        QCOMPARE(changes.count, 1);
        QVERIFY2(std::abs(degrees(widget.value().argumentOfPerigee) - 30.0) < 1.0,
                 qPrintable(QString::number(degrees(widget.value().argumentOfPerigee))));
        QCOMPARE(widget.value().rightAscensionOfAscendingNode, 0.0);
        QCOMPARE(widget.value().semiMajorAxis, elements.semiMajorAxis);
    }

    void draggingTheOrbitOutwardsStretchesTheSemiMajorAxis() {
        OrbitalElementsWidget widget;
        KeplerianElements elements = sunSynchronous();
        elements.argumentOfPerigee = 0.0;
        elements.rightAscensionOfAscendingNode = 0.0;
        widget.setValue(elements);
        QVERIFY(test::showForTest(widget, {440, 540}));
        const QPointF focus = widget.focusPosition();
        const QPointF onOrbit = widget.pointOnOrbit(std::numbers::pi);  // apogee, away from markers
        const QPointF outward = focus + 1.2 * (onOrbit - focus);
        test::drag(&widget, onOrbit, outward, 3);
        const double ratio = widget.value().semiMajorAxis / elements.semiMajorAxis;
        QVERIFY2(std::abs(ratio - 1.2) < 0.02, qPrintable(QString::number(ratio)));
        QCOMPARE(widget.value().inclination, elements.inclination);
    }

    void draggingTheBackgroundTurnsTheNodeAndTheStripTheInclination() {
        OrbitalElementsWidget widget;
        KeplerianElements elements = sunSynchronous();
        elements.rightAscensionOfAscendingNode = 0.0;
        elements.inclination = radians(45.0);
        widget.setValue(elements);
        QVERIFY(test::showForTest(widget, {440, 540}));
        const QRectF area = widget.orbitArea();
        const QPointF focus = widget.focusPosition();
        // A corner of the view, far from the orbit: a quarter turn counter-clockwise.
        const double reach = 0.48 * std::min(area.width(), area.height());
        const QPointF from = focus + QPointF(reach, 0.0);
        const QPointF to = focus + QPointF(0.0, -reach);
        test::drag(&widget, from, to, 4);
        QVERIFY2(
            std::abs(degrees(widget.value().rightAscensionOfAscendingNode) - 90.0) < 1.0,
            qPrintable(QString::number(degrees(widget.value().rightAscensionOfAscendingNode))));

        const QRectF strip = widget.inclinationArea();
        test::drag(&widget, strip.center(), strip.center() - QPointF(0, strip.height() / 18.0));
        QVERIFY2(std::abs(degrees(widget.value().inclination) - 55.0) < 0.5,
                 qPrintable(QString::number(degrees(widget.value().inclination))));
    }

    void theKnobSetsTheMeanAnomaly() {
        OrbitalElementsWidget widget;
        widget.setValue(sunSynchronous());
        QVERIFY(test::showForTest(widget, {440, 540}));
        Recorder<KeplerianElements> changes;
        connect(&widget, &OrbitalElementsWidget::valueChanged,
                [&](const KeplerianElements& v) { changes(v); });
        KnobWidget* knob = widget.meanAnomalyKnob();
        test::turnWheel(knob, QPointF(knob->width() / 2.0, knob->height() / 2.0), 5);
        QCOMPARE(changes.count, 1);
        QVERIFY(std::abs(degrees(widget.value().meanAnomaly) - 15.0) < 1e-9);
        QCOMPARE(widget.findChild<QDoubleSpinBox*>("meanAnomaly")->value(), 15.0);
    }

    void rendersTheOrbit() {
        OrbitalElementsWidget widget;
        KeplerianElements elements = sunSynchronous();
        elements.semiMajorAxis = 24000e3;
        elements.eccentricity = 0.55;
        elements.inclination = radians(28.5);
        elements.meanAnomaly = radians(60.0);
        widget.setValue(elements);
        QVERIFY(test::showForTest(widget, {440, 540}));
        QVERIFY(test::distinctColours(
                    test::saveScreenshot(widget, QStringLiteral("orbital-elements"))) > 50);
    }
};

LEME_WIDGET_TEST(OrbitalElementsWidgetTest);
#include "test_orbital_elements_widget.moc"
