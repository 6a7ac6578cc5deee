#pragma once

// Steers a 3-vector: drag the arrow tip over a shaded sphere to choose a direction, or type
// azimuth, elevation and magnitude. value = scale * magnitude * direction, so with a scale of
// 1.5e11 m a magnitude of 1 puts the Sun at about 1 AU (thesis Fig 6.9a).

#include <QWidget>

#include "orthographic_view.h"
#include "readout_label.h"
#include "steering_value.h"

class QDoubleSpinBox;
class QLabel;

namespace leme::widgets {

class Vector3DWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging)
    Q_PROPERTY(leme::widgets::SteeringField steeringField READ steeringField WRITE setSteeringField)
  public:
    explicit Vector3DWidget(QWidget* parent = nullptr);

    /// Vector3 or a 3-element double array, any dimension.
    static QList<ValueSignature> acceptedValues();

    Vec3 value() const { return value_; }
    Vec3 direction() const { return direction_; }
    /// The value's length in multiples of scale().
    double magnitude() const { return magnitude_; }

    double scale() const { return scale_; }
    /// Keeps direction and magnitude, so the value becomes scale * magnitude * direction.
    /// Does not emit. `unit` is shown after the scale ("m").
    void setScale(double scale, const QString& unit = {});

    /// Names of the X, Y, Z axes drawn on the sphere and of the frame ("J2000").
    void setFrameLabels(const QStringList& axisNames, const QString& frameName = {});

    bool isDragging() const { return drag_ != Drag::None; }

    /// The steering contract (steering_value.h): the value as x, y, z.
    QList<double> steeringValue() const { return steeringList(value_); }
    void setSteeringValue(const QList<double>& value);
    /// A magnitude of 1 becomes the field's present length, in its unit (1 AU for the Sun).
    SteeringField steeringField() const { return steeringField_; }
    void setSteeringField(const SteeringField& field);

    /// Where the unit sphere is drawn, in widget coordinates.
    QRectF sphereArea() const;
    /// Screen position of the arrow tip.
    QPointF tipPosition() const;
    const OrthographicView& view() const { return view_; }

    QSize sizeHint() const override { return {280, 360}; }
    QSize minimumSizeHint() const override { return {200, 260}; }

  public Q_SLOTS:
    /// Shows `value` without emitting; ignored while the user drags the arrow.
    void setValue(const leme::widgets::Vec3& value);

  Q_SIGNALS:
    /// Emitted for every change the user makes, never for setValue().
    void valueChanged(const leme::widgets::Vec3& value);
    /// The user released the arrow or committed a field.
    void editingFinished();
    void steeringValueChanged(const QList<double>& value);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

  private:
    enum class Drag { None, Tip, View };

    void applyUserEdit(const Vec3& direction, double magnitude);
    void onFieldEdited();
    void showValueInFields();

    OrthographicView view_;
    Vec3 value_{1.0, 0.0, 0.0};
    Vec3 direction_{1.0, 0.0, 0.0};
    double magnitude_ = 1.0;
    double scale_ = 1.0;
    QString unit_;
    SteeringField steeringField_;
    QStringList axisNames_{QStringLiteral("X"), QStringLiteral("Y"), QStringLiteral("Z")};
    QString frameName_;

    Drag drag_ = Drag::None;
    bool dragBehind_ = false;
    QPointF lastPosition_;

    QWidget* fieldPanel_;
    QDoubleSpinBox* azimuthField_;
    QDoubleSpinBox* elevationField_;
    QDoubleSpinBox* magnitudeField_;
    QLabel* scaleLabel_;
    ReadoutLabel* readout_;  // at the frame rate
};

}  // namespace leme::widgets
