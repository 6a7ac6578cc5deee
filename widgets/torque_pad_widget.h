#pragma once

// Injects a perturbation torque by dragging, the desktop form of the thesis's tablet gesture
// interface (C.3). In the pad, the drag's direction from the centre is the torque's direction
// about the first two axes and its distance the magnitude (the rim is maxTorque); the bar on
// the right sets the third axis. On release the torque returns to zero, unless latched.

#include <QWidget>

#include "steering_value.h"

class QCheckBox;
class QLabel;

namespace leme::widgets {

class TorquePadWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging)
  public:
    explicit TorquePadWidget(QWidget* parent = nullptr);

    /// A torque: Vector3 (or 3-element array) of dimension M L^2 T^-2.
    static QList<ValueSignature> acceptedValues();

    /// N m, body axes.
    Vec3 value() const { return value_; }

    double maxTorque() const { return maxTorque_; }
    void setMaxTorque(double newtonMetres);

    bool isLatched() const;
    /// Latched: the torque stays at the last dragged value after release.
    void setLatched(bool latched);

    void setAxisNames(const QStringList& names);

    bool isDragging() const { return drag_ != Drag::None; }

    /// The steering contract (steering_value.h): the value as x, y, z (N m).
    QList<double> steeringValue() const { return steeringList(value_); }
    void setSteeringValue(const QList<double>& value);

    QRectF padArea() const;
    QRectF thirdAxisArea() const;

    QSize sizeHint() const override { return {300, 300}; }
    QSize minimumSizeHint() const override { return {200, 200}; }

  public Q_SLOTS:
    /// Shows the torque without emitting; ignored while the user drags.
    void setValue(const leme::widgets::Vec3& torque);

  Q_SIGNALS:
    void valueChanged(const leme::widgets::Vec3& torque);
    void editingFinished();
    void steeringValueChanged(const QList<double>& value);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

  private:
    enum class Drag { None, Plane, ThirdAxis };

    void dragTo(const QPointF& position);
    void applyUserEdit(const Vec3& torque);
    void showReadout();

    Vec3 value_{0.0, 0.0, 0.0};
    double maxTorque_ = 0.01;
    QStringList axisNames_{QStringLiteral("X"), QStringLiteral("Y"), QStringLiteral("Z")};
    Drag drag_ = Drag::None;

    QWidget* fieldPanel_;
    QCheckBox* latch_;
    QLabel* readout_;
};

}  // namespace leme::widgets
