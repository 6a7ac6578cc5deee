#pragma once

// Steers an attitude quaternion (x, y, z, w): a trackball turns a body-axes gizmo (X red,
// Y green, Z blue); yaw/pitch/roll (Euler 3-2-1, degrees) and raw x, y, z, w can be typed.
// The value is always normalised.

#include <QWidget>
#include <array>

#include "orthographic_view.h"
#include "quaternion_math.h"
#include "steering_value.h"

class QDoubleSpinBox;

namespace leme::widgets {

class QuaternionWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging)
  public:
    explicit QuaternionWidget(QWidget* parent = nullptr);

    /// Quaternion or a 4-element dimensionless double array.
    static QList<ValueSignature> acceptedValues();

    /// x, y, z, w, of unit length.
    Quat value() const { return value_; }
    Euler321 euler() const { return toEuler321(value_); }

    bool isDragging() const { return dragging_; }

    /// The steering contract (steering_value.h): the value as x, y, z, w.
    QList<double> steeringValue() const { return steeringList(value_); }
    void setSteeringValue(const QList<double>& value);

    /// Where the trackball is drawn, in widget coordinates.
    QRectF trackballArea() const;
    const OrthographicView& view() const { return view_; }

    QSize sizeHint() const override { return {300, 420}; }
    QSize minimumSizeHint() const override { return {220, 320}; }

  public Q_SLOTS:
    /// Shows the normalised `value` without emitting; ignored while the user drags.
    void setValue(const leme::widgets::Quat& value);

  Q_SIGNALS:
    /// Emitted for every change the user makes (always normalised), never for setValue().
    void valueChanged(const leme::widgets::Quat& value);
    void editingFinished();
    void steeringValueChanged(const QList<double>& value);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

  private:
    void applyUserEdit(const Quat& value);
    void onEulerEdited();
    void onComponentEdited();
    void showValueInFields();

    OrthographicView view_;
    Quat value_ = kIdentityQuat;

    bool dragging_ = false;
    Vec3 pressPoint_{};
    Quat pressValue_ = kIdentityQuat;

    QWidget* fieldPanel_;
    std::array<QDoubleSpinBox*, 3> eulerFields_{};      // yaw, pitch, roll
    std::array<QDoubleSpinBox*, 4> componentFields_{};  // x, y, z, w
};

}  // namespace leme::widgets
