#pragma once

// A number within a range: a slider to drag, an editable field for the exact value and a unit.
// The value is kept exactly as typed or set; the slider only quantises what it produces.

#include <QWidget>

#include "steering_value.h"

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace leme::widgets {

class SliderWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging)
    Q_PROPERTY(leme::widgets::SteeringField steeringField READ steeringField WRITE setSteeringField)
  public:
    explicit SliderWidget(QWidget* parent = nullptr);

    /// A double or an integer, any dimension.
    static QList<ValueSignature> acceptedValues();

    double value() const { return value_; }
    double minimum() const { return minimum_; }
    double maximum() const { return maximum_; }
    /// Clamps the value into the new range. Does not emit.
    void setRange(double minimum, double maximum);
    void setDecimals(int decimals);
    void setUnit(const QString& unit);
    void setLabel(const QString& label);

    bool isDragging() const;

    /// The steering contract (steering_value.h): the value as one number.
    QList<double> steeringValue() const { return steeringList(value_); }
    void setSteeringValue(const QList<double>& value);
    /// A bounded field sets the range; the unit is the field's.
    SteeringField steeringField() const { return steeringField_; }
    void setSteeringField(const SteeringField& field);

    /// Positions across the slider's travel (for the slider's own integer steps).
    static constexpr int kSliderSteps = 10000;

    QSlider* slider() const { return slider_; }
    QDoubleSpinBox* field() const { return field_; }

    QSize sizeHint() const override { return {280, 40}; }

  public Q_SLOTS:
    /// Shows `value` (clamped) without emitting; ignored while the user drags.
    void setValue(double value);

  Q_SIGNALS:
    void valueChanged(double value);
    void editingFinished();
    void steeringValueChanged(const QList<double>& value);

  private:
    void applyUserEdit(double value);
    void onSliderMoved(int position);
    void showValue();

    double minimum_ = 0.0;
    double maximum_ = 100.0;
    double value_ = 0.0;
    SteeringField steeringField_;

    QLabel* label_;
    QSlider* slider_;
    QDoubleSpinBox* field_;
    QLabel* unit_;
};

}  // namespace leme::widgets
