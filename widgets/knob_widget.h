#pragma once

// A dial for one number: drag around the centre, turn the wheel or use the arrow keys; Shift
// gives fine steps. With wrapping (the default) a full turn spans the range and the value wraps
// from maximum to minimum, as an angle does (thesis Fig 6.9c turns the solar panel with it).

#include <QWidget>

#include "steering_value.h"

namespace leme::widgets {

class KnobWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging)
    Q_PROPERTY(leme::widgets::SteeringField steeringField READ steeringField WRITE setSteeringField)
  public:
    explicit KnobWidget(QWidget* parent = nullptr);

    /// A double or an integer, any dimension.
    static QList<ValueSignature> acceptedValues();

    double value() const { return value_; }
    double minimum() const { return minimum_; }
    double maximum() const { return maximum_; }
    /// Keeps the value inside the new range (wrapped or clamped). Does not emit.
    void setRange(double minimum, double maximum);

    bool wrapping() const { return wrapping_; }
    void setWrapping(bool wrapping);

    /// Wheel and arrow-key step; Shift uses fineStep (singleStep / 10 unless set).
    void setSingleStep(double step);
    void setFineStep(double step) {
        fineStep_ = step;
        fineStepSet_ = true;
    }
    double singleStep() const { return singleStep_; }
    double fineStep() const { return fineStep_; }

    void setUnit(const QString& unit);
    void setDecimals(int decimals);
    QString unit() const { return unit_; }

    bool isDragging() const { return dragging_; }

    /// The steering contract (steering_value.h): the value as one number.
    QList<double> steeringValue() const { return steeringList(value_); }
    void setSteeringValue(const QList<double>& value);
    /// A field in radians makes the knob an angle over [0, 2 pi), wrapping; a bounded field
    /// sets the range (no wrapping); the unit is the field's.
    SteeringField steeringField() const { return steeringField_; }
    void setSteeringField(const SteeringField& field);

    /// Angle of the pointer for a value, in degrees clockwise from 12 o'clock.
    double pointerAngle(double value) const;
    /// The screen point at `angle` (degrees clockwise from 12 o'clock), `fraction` of the radius
    /// out from the centre.
    QPointF pointAt(double angle, double fraction = 0.8) const;

    QSize sizeHint() const override { return {140, 150}; }
    QSize minimumSizeHint() const override { return {80, 90}; }

  public Q_SLOTS:
    /// Shows `value` (wrapped or clamped) without emitting; ignored while the user drags.
    void setValue(double value);

  Q_SIGNALS:
    void valueChanged(double value);
    void editingFinished();
    void steeringValueChanged(const QList<double>& value);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

  private:
    double sweepDegrees() const { return wrapping_ ? 360.0 : 300.0; }
    double fitted(double value) const;
    double angleOf(const QPointF& position) const;
    QPointF centre() const;
    double radius() const;
    void applyUserEdit(double value);

    double minimum_ = 0.0;
    double maximum_ = 360.0;
    double value_ = 0.0;
    bool wrapping_ = true;
    double singleStep_ = 1.0;
    double fineStep_ = 0.1;
    bool fineStepSet_ = false;
    int decimals_ = 2;
    QString unit_;
    SteeringField steeringField_;

    bool dragging_ = false;
    double dragLastAngle_ = 0.0;
    double dragValue_ = 0.0;  // unwrapped running value, so wrapping never loses a turn
};

}  // namespace leme::widgets
