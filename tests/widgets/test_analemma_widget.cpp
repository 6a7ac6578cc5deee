#include <QDateTimeEdit>
#include <QTest>

#include "widget_test_support.h"
#include "widgets/analemma_widget.h"
#include "widgets/vector_math.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

namespace {

QDateTime utc(int year, int month, int day, int hour = 12, int minute = 0) {
    return QDateTime(QDate(year, month, day), QTime(hour, minute), Qt::UTC);
}

}  // namespace

class AnalemmaWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void declinationAtTheSolsticesAndEquinoxes() {
        // 2024 solstices and equinoxes (USNO): within the formula's 0.01° plus the rounding.
        QVERIFY(std::abs(degrees(sunAt(utc(2024, 6, 20, 20, 51)).declination) - 23.44) < 0.02);
        QVERIFY(std::abs(degrees(sunAt(utc(2024, 12, 21, 9, 20)).declination) + 23.44) < 0.02);
        QVERIFY(std::abs(degrees(sunAt(utc(2024, 3, 20, 3, 6)).declination)) < 0.02);
        QVERIFY(std::abs(degrees(sunAt(utc(2024, 9, 22, 12, 44)).declination)) < 0.02);
    }

    void equationOfTimeExtremes() {
        double highest = -100.0, lowest = 100.0;
        QDate highestDate, lowestDate;
        for (QDate day(2024, 1, 1); day.year() == 2024; day = day.addDays(1)) {
            const double minutes = sunAt(QDateTime(day, QTime(12, 0), Qt::UTC)).equationOfTime;
            if (minutes > highest) highest = minutes, highestDate = day;
            if (minutes < lowest) lowest = minutes, lowestDate = day;
        }
        QVERIFY2(std::abs(highest - 16.4) < 0.15, qPrintable(QString::number(highest)));
        QVERIFY2(std::abs(lowest + 14.2) < 0.15, qPrintable(QString::number(lowest)));
        QVERIFY2(std::abs(highestDate.daysTo(QDate(2024, 11, 3))) <= 2,
                 qPrintable(highestDate.toString()));
        QVERIFY2(std::abs(lowestDate.daysTo(QDate(2024, 2, 11))) <= 2,
                 qPrintable(lowestDate.toString()));
    }

    void sunDistanceAndDirection() {
        const SunState perihelion = sunAt(utc(2024, 1, 3, 0, 0));
        QVERIFY(std::abs(perihelion.distance - 0.98331) < 1e-4);
        const SunState june = sunAt(utc(2024, 6, 20, 20, 51));
        QVERIFY(std::abs(norm(june.direction) - 1.0) < 1e-15);
        QVERIFY(std::abs(degrees(june.rightAscension) - 90.0) < 0.05);  // at the solstice
    }

    void setDateTimeDoesNotEmit() {
        AnalemmaWidget widget;
        Recorder<QDateTime> changes;
        connect(&widget, &AnalemmaWidget::dateTimeChanged, [&](const QDateTime& v) { changes(v); });
        widget.setDateTime(utc(2025, 7, 14, 9, 30));
        QCOMPARE(widget.dateTime(), utc(2025, 7, 14, 9, 30));
        QCOMPARE(widget.year(), 2025);
        QCOMPARE(widget.timeOfDay(), QTime(9, 30));
        QCOMPARE(changes.count, 0);
        // Following a live Sun position: the day whose Sun is nearest.
        const SunState october = sunAt(utc(2025, 10, 5, 9, 30));
        widget.setValue((1.5e11) * october.direction);
        QCOMPARE(widget.dateTime(), utc(2025, 10, 5, 9, 30));
        QCOMPARE(changes.count, 0);
    }

    void clickingTheCurvePicksTheDay() {
        AnalemmaWidget widget;
        widget.setDateTime(utc(2024, 1, 1));
        QVERIFY(test::showForTest(widget, {320, 440}));
        Recorder<QDateTime> dates;
        Recorder<Vec3> positions;
        connect(&widget, &AnalemmaWidget::dateTimeChanged, [&](const QDateTime& v) { dates(v); });
        connect(&widget, &AnalemmaWidget::valueChanged, [&](const Vec3& v) { positions(v); });
        QTest::mouseClick(&widget, Qt::LeftButton, Qt::NoModifier,
                          widget.pointForDate(QDate(2024, 5, 1)).toPoint());
        QCOMPARE(dates.count, 1);
        QCOMPARE(positions.count, 1);
        QVERIFY2(std::abs(dates.last.date().daysTo(QDate(2024, 5, 1))) <= 1,
                 qPrintable(dates.last.toString()));
        QCOMPARE(dates.last.time(), QTime(12, 0));
        const SunState sun = sunAt(dates.last);
        QVERIFY(std::abs(norm(positions.last) - sun.distance * kAstronomicalUnit) < 1.0);

        // Dragging down towards the December solstice walks the date along the curve.
        test::drag(&widget, widget.pointForDate(QDate(2024, 10, 1)),
                   widget.pointForDate(QDate(2024, 11, 20)), 4);
        QVERIFY2(std::abs(widget.dateTime().date().daysTo(QDate(2024, 11, 20))) <= 2,
                 qPrintable(widget.dateTime().toString()));
    }

    void draggingThroughTheCrossingStaysOnItsBranch() {
        AnalemmaWidget widget;
        widget.setDateTime(utc(2024, 1, 1));
        QVERIFY(test::showForTest(widget, {320, 440}));
        // The figure eight crosses itself in mid April and early September: drag down through
        // the crossing along the spring branch and end in late March, not in September.
        test::drag(&widget, widget.pointForDate(QDate(2024, 5, 10)),
                   widget.pointForDate(QDate(2024, 3, 25)), 12);
        QVERIFY2(std::abs(widget.dateTime().date().daysTo(QDate(2024, 3, 25))) <= 2,
                 qPrintable(widget.dateTime().toString()));
    }

    void typedDateTimeIsExact() {
        AnalemmaWidget widget;
        widget.setDateTime(utc(2024, 1, 1));
        Recorder<QDateTime> dates;
        connect(&widget, &AnalemmaWidget::dateTimeChanged, [&](const QDateTime& v) { dates(v); });
        widget.findChild<QDateTimeEdit*>("dateTime")->setDateTime(utc(2024, 8, 15, 6, 45));
        QCOMPARE(dates.count, 1);
        QCOMPARE(widget.dateTime(), utc(2024, 8, 15, 6, 45));
        QCOMPARE(widget.timeOfDay(), QTime(6, 45));  // the curve is traced at the typed time
    }

    void rendersTheFigureEight() {
        AnalemmaWidget widget;
        widget.setDateTime(utc(2024, 6, 21));
        QVERIFY(test::showForTest(widget, {320, 440}));
        QVERIFY(test::distinctColours(test::saveScreenshot(widget, QStringLiteral("analemma"))) >
                30);
    }
};

LEME_WIDGET_TEST(AnalemmaWidgetTest);
#include "test_analemma_widget.moc"
