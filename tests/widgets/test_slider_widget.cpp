#include <QDoubleSpinBox>
#include <QSlider>
#include <QStyleOptionSlider>
#include <QTest>

#include "widget_test_support.h"
#include "widgets/slider_widget.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

namespace {

QRect handleRect(QSlider* slider) {
    QStyleOptionSlider option;
    option.initFrom(slider);
    option.orientation = slider->orientation();
    option.minimum = slider->minimum();
    option.maximum = slider->maximum();
    option.sliderPosition = slider->sliderPosition();
    option.sliderValue = slider->value();
    option.singleStep = slider->singleStep();
    option.pageStep = slider->pageStep();
    option.subControls = QStyle::SC_SliderHandle | QStyle::SC_SliderGroove;
    return slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle,
                                           slider);
}

}  // namespace

class SliderWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void setValueKeepsExactValuesAndDoesNotEmit() {
        SliderWidget slider;
        Recorder<double> changes;
        connect(&slider, &SliderWidget::valueChanged, [&](double v) { changes(v); });
        slider.setRange(-2.5, 7.5);
        slider.setValue(1.23456789);
        QCOMPARE(slider.value(), 1.23456789);  // not quantised to the slider's steps
        slider.setValue(100.0);
        QCOMPARE(slider.value(), 7.5);
        QCOMPARE(changes.count, 0);
    }

    void draggingTheHandleRightIncreasesTheValue() {
        SliderWidget slider;
        slider.setRange(0.0, 10.0);
        QVERIFY(test::showForTest(slider, {320, 40}));
        Recorder<double> changes;
        int finished = 0;
        connect(&slider, &SliderWidget::valueChanged, [&](double v) { changes(v); });
        connect(&slider, &SliderWidget::editingFinished, [&] { ++finished; });
        QSlider* handle = slider.slider();
        const QPoint grab = handleRect(handle).center();
        QTest::mousePress(handle, Qt::LeftButton, Qt::NoModifier, grab);
        QVERIFY(slider.isDragging());
        slider.setValue(9.0);  // a live field must not fight the hand
        QCOMPARE(slider.value(), 0.0);
        QTest::mouseMove(handle, grab + QPoint(handle->width() / 2, 0));
        QTest::mouseRelease(handle, Qt::LeftButton, Qt::NoModifier,
                            grab + QPoint(handle->width() / 2, 0));
        QCOMPARE(changes.count, 1);
        QCOMPARE(finished, 1);
        QVERIFY2(slider.value() > 4.0 && slider.value() < 6.5,
                 qPrintable(QString::number(slider.value())));
        QCOMPARE(slider.field()->value(), slider.value());
    }

    void typedValueIsExact() {
        SliderWidget slider;
        slider.setRange(0.0, 10.0);
        slider.setDecimals(4);
        Recorder<double> changes;
        connect(&slider, &SliderWidget::valueChanged, [&](double v) { changes(v); });
        QDoubleSpinBox* field = slider.field();
        field->selectAll();
        QTest::keyClicks(field, "3.1416");
        QTest::keyClick(field, Qt::Key_Return);
        QCOMPARE(changes.count, 1);
        QCOMPARE(slider.value(), 3.1416);
        QCOMPARE(slider.slider()->value(), 3142);
    }

    void renders() {
        SliderWidget slider;
        slider.setLabel(QStringLiteral("Gain"));
        slider.setUnit(QStringLiteral("V"));
        slider.setValue(42.0);
        QVERIFY(test::showForTest(slider, {320, 40}));
        QVERIFY(test::distinctColours(test::saveScreenshot(slider, QStringLiteral("slider"))) > 5);
    }
};

LEME_WIDGET_TEST(SliderWidgetTest);
#include "test_slider_widget.moc"
