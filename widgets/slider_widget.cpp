#include "slider_widget.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <algorithm>
#include <cmath>

namespace leme::widgets {

SliderWidget::SliderWidget(QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      field_(new QDoubleSpinBox(this)),
      unit_(new QLabel(this)) {
    slider_->setObjectName(QStringLiteral("slider"));
    field_->setObjectName(QStringLiteral("field"));
    slider_->setRange(0, kSliderSteps);
    slider_->setPageStep(kSliderSteps / 20);
    field_->setKeyboardTracking(false);  // act on committed numbers only
    field_->setDecimals(3);
    label_->hide();
    unit_->hide();

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(label_);
    layout->addWidget(slider_, 1);
    layout->addWidget(field_);
    layout->addWidget(unit_);

    // valueChanged follows drags, clicks on the groove and keys; setValue blocks it.
    connect(slider_, &QSlider::valueChanged, this, &SliderWidget::onSliderMoved);
    connect(slider_, &QSlider::sliderReleased, this, &SliderWidget::editingFinished);
    connect(field_, &QDoubleSpinBox::valueChanged, this, [this](double typed) {
        applyUserEdit(typed);
        Q_EMIT editingFinished();
    });
    setRange(0.0, 100.0);
    connect(this, &SliderWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

void SliderWidget::setSteeringValue(const QList<double>& value) {
    if (value.size() == 1) setValue(value.front());
}

void SliderWidget::setSteeringField(const SteeringField& field) {
    steeringField_ = field;
    if (field.isBounded()) {
        setRange(field.minimum, field.maximum);
    } else {
        // An open side reaches twice the present value's size (1 for zero), so the value is
        // inside the range and not clamped to the default [0, 100].
        const double present = field.value.size() == 1 ? field.value.front() : 0.0;
        const double reach =
            present != 0.0 && std::isfinite(present) ? 2.0 * std::abs(present) : 1.0;
        const double low = std::isfinite(field.minimum) ? field.minimum
                           : present < 0.0              ? -reach
                                                        : 0.0;
        const double high =
            std::isfinite(field.maximum) ? field.maximum : std::max(reach, low + reach);
        setRange(low, high);
    }
    setUnit(field.unit);
}

QList<ValueSignature> SliderWidget::acceptedValues() {
    return {{ValueKind::Double, 1, {}}, {ValueKind::Integer, 1, {}}};
}

void SliderWidget::setRange(double minimum, double maximum) {
    minimum_ = std::min(minimum, maximum);
    maximum_ = std::max(minimum, maximum);
    value_ = std::clamp(value_, minimum_, maximum_);
    const QSignalBlocker block(field_);
    field_->setRange(minimum_, maximum_);
    field_->setSingleStep((maximum_ - minimum_) / 100.0);
    showValue();
}

void SliderWidget::setDecimals(int decimals) {
    const QSignalBlocker block(field_);
    field_->setDecimals(decimals);
    field_->setRange(minimum_, maximum_);
    showValue();
}

void SliderWidget::setUnit(const QString& unit) {
    unit_->setText(unit);
    unit_->setVisible(!unit.isEmpty());
}

void SliderWidget::setLabel(const QString& label) {
    label_->setText(label);
    label_->setVisible(!label.isEmpty());
}

bool SliderWidget::isDragging() const { return slider_->isSliderDown(); }

void SliderWidget::setValue(double value) {
    if (isDragging()) return;
    value_ = std::clamp(value, minimum_, maximum_);
    showValue();
}

void SliderWidget::applyUserEdit(double value) {
    const double newValue = std::clamp(value, minimum_, maximum_);
    if (newValue == value_) return;
    value_ = newValue;
    showValue();
    Q_EMIT valueChanged(value_);
}

void SliderWidget::onSliderMoved(int position) {
    applyUserEdit(minimum_ + (maximum_ - minimum_) * position / kSliderSteps);
}

void SliderWidget::showValue() {
    const QSignalBlocker blockSlider(slider_);
    const QSignalBlocker blockField(field_);
    const double span = maximum_ - minimum_;
    const double fraction = span > 0.0 ? (value_ - minimum_) / span : 0.0;
    slider_->setValue(static_cast<int>(std::lround(fraction * kSliderSteps)));
    field_->setValue(value_);
}

}  // namespace leme::widgets
