#include <QDoubleSpinBox>
#include <QTest>
#include <algorithm>

#include "widget_test_support.h"
#include "widgets/irradiance_widget.h"
#include "widgets/sun_ephemeris.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

class IrradianceWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void extremesAtPerihelionAndAphelion() {
        IrradianceWidget widget;
        widget.setYear(2024);
        const std::vector<double>& daily = widget.dailyIrradiance();
        QCOMPARE(daily.size(), std::size_t{366});
        const auto highest = std::max_element(daily.begin(), daily.end());
        const auto lowest = std::min_element(daily.begin(), daily.end());
        // Perihelion 2024-01-03 (day index 2) at 0.98331 AU, aphelion 2024-07-05 (index 186)
        // at 1.01673 AU: 1361 / r^2.
        QVERIFY2(std::abs(std::distance(daily.begin(), highest) - 2) <= 2,
                 qPrintable(QString::number(std::distance(daily.begin(), highest))));
        QVERIFY2(std::abs(std::distance(daily.begin(), lowest) - 186) <= 3,
                 qPrintable(QString::number(std::distance(daily.begin(), lowest))));
        QVERIFY2(std::abs(*highest - 1361.0 / (0.98331 * 0.98331)) < 0.5,
                 qPrintable(QString::number(*highest)));
        QVERIFY2(std::abs(*lowest - 1361.0 / (1.01673 * 1.01673)) < 0.5,
                 qPrintable(QString::number(*lowest)));
    }

    void levelAndDistanceConvert() {
        QCOMPARE(distanceForIrradiance(1361.0), kAstronomicalUnit);
        QVERIFY(std::abs(irradianceAtDistance(distanceForIrradiance(1405.0)) - 1405.0) < 1e-9);
    }

    void setValueDoesNotEmit() {
        IrradianceWidget widget;
        Recorder<double> changes;
        connect(&widget, &IrradianceWidget::valueChanged, [&](double v) { changes(v); });
        widget.setValue(1.01 * kAstronomicalUnit);
        QVERIFY(std::abs(widget.value() / (1.01 * kAstronomicalUnit) - 1.0) < 1e-15);
        QVERIFY(std::abs(widget.level() - 1361.0 / (1.01 * 1.01)) < 1e-9);
        QCOMPARE(changes.count, 0);
    }

    void draggingUpRaisesTheLevelAndBringsTheSunCloser() {
        IrradianceWidget widget;
        widget.setYear(2024);
        widget.setLevel(1361.0);
        QVERIFY(test::showForTest(widget, {380, 320}));
        Recorder<double> distances;
        connect(&widget, &IrradianceWidget::valueChanged, [&](double v) { distances(v); });
        const double x = widget.plotArea().center().x();
        const QPointF from(x, widget.yForLevel(1361.0));
        const QPointF to(x, widget.yForLevel(1400.0));
        test::drag(&widget, from, to, 2);
        QVERIFY(distances.count >= 2 && distances.count <= 3);  // the press may land a pixel off
        QVERIFY2(std::abs(widget.level() - 1400.0) < 1.0,
                 qPrintable(QString::number(widget.level())));
        QVERIFY(distances.last < kAstronomicalUnit);
        QCOMPARE(distances.last, distanceForIrradiance(widget.level()));
    }

    void typedLevelIsExactAndShowsItsDates() {
        IrradianceWidget widget;
        widget.setYear(2024);
        widget.setLevel(1350.0);
        Recorder<double> distances;
        connect(&widget, &IrradianceWidget::valueChanged, [&](double v) { distances(v); });
        widget.findChild<QDoubleSpinBox*>("level")->setValue(1361.0);
        QCOMPARE(distances.count, 1);
        QCOMPARE(distances.last, kAstronomicalUnit);
        const QList<QDate> dates = widget.datesAtLevel();
        QCOMPARE(dates.size(), 2);  // 1 AU is crossed in early April and early October
        QCOMPARE(dates[0].month(), 4);
        QCOMPARE(dates[1].month(), 10);
    }

    void rendersTheProfile() {
        IrradianceWidget widget;
        widget.setYear(2024);
        widget.setLevel(1390.0);
        QVERIFY(test::showForTest(widget, {380, 320}));
        QVERIFY(test::distinctColours(test::saveScreenshot(widget, QStringLiteral("irradiance"))) >
                30);
    }
};

LEME_WIDGET_TEST(IrradianceWidgetTest);
#include "test_irradiance_widget.moc"
