#pragma once

// Steers the six Keplerian elements (thesis C.1), each with its own gesture on a drawing of the
// orbit laid in its plane (the reference direction to the right, angles counter-clockwise):
//   - drag the orbit line outwards or inwards: semi-major axis;
//   - the mouse wheel over the drawing (Shift: fine steps): eccentricity;
//   - drag the perigee marker round the focus: argument of perigee;
//   - drag the ascending-node marker or the empty background round the focus: RAAN;
//   - drag up or down in the edge-on strip at the right: inclination;
//   - the knob: mean anomaly.
// On a touch screen, a pinch scales the semi-major axis and its rotation turns the RAAN; a
// two-finger vertical pan sets the inclination. Every element also has an exact field (km and
// degrees shown; metres and radians in the API).

#include <QWidget>
#include <array>

#include "keplerian_elements.h"
#include "steering_value.h"

class QDoubleSpinBox;
class QGestureEvent;

namespace leme::widgets {

class KnobWidget;

class OrbitalElementsWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging)
  public:
    explicit OrbitalElementsWidget(QWidget* parent = nullptr);

    /// A 6-element double array: a, e, i, RAAN, argument of perigee, mean anomaly.
    static QList<ValueSignature> acceptedValues();
    /// Or the six fields of a model, then its UpdateStateVector (SCDynamics: SCDyn_P_SemiMajorAxis,
    /// _Eccentricity, _Inclination, _RAAN, _ArgPerigee, _MeanAnomaly).
    static ModelSignature acceptedModel();

    KeplerianElements value() const { return elements_; }

    /// A drag on the drawing, on the mean-anomaly knob or a touch gesture is in progress.
    bool isDragging() const;

    /// The steering contract (steering_value.h): a, e, i, RAAN, argument of perigee, mean
    /// anomaly (m, rad).
    QList<double> steeringValue() const { return steeringList(elements_.toArray()); }
    void setSteeringValue(const QList<double>& value);

    /// Geometry of the drawing, in widget coordinates.
    QRectF orbitArea() const;
    QRectF inclinationArea() const;
    QPointF focusPosition() const;
    /// Screen point of the orbit at a true anomaly (0: the perigee).
    QPointF pointOnOrbit(double trueAnomaly) const;
    QPointF perigeePosition() const { return pointOnOrbit(0.0); }
    QPointF ascendingNodePosition() const;
    KnobWidget* meanAnomalyKnob() const { return meanAnomalyKnob_; }

    QSize sizeHint() const override { return {420, 520}; }
    QSize minimumSizeHint() const override { return {320, 420}; }

  public Q_SLOTS:
    /// Shows the elements (angles wrapped, e clamped to [0, 0.99]) without emitting; ignored
    /// while the user drags.
    void setValue(const leme::widgets::KeplerianElements& elements);

  Q_SIGNALS:
    void valueChanged(const leme::widgets::KeplerianElements& elements);
    void editingFinished();
    void steeringValueChanged(const QList<double>& value);

  protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    enum class Drag { None, SemiMajorAxis, Perigee, Node, Inclination };
    enum Field { kSemiMajorAxis, kEccentricity, kInclination, kNode, kPerigee, kMeanAnomaly };

    static KeplerianElements fitted(KeplerianElements elements);
    void applyUserEdit(const KeplerianElements& elements);
    void onFieldEdited(std::size_t field, double shown);
    void showElements();
    void fitScale();
    double screenAngle(const QPointF& position) const;
    double distanceToOrbit(const QPointF& position) const;
    bool handleGesture(QGestureEvent* event);

    KeplerianElements elements_;
    double pixelsPerMetre_ = 1e-4;  // frozen during a drag, so the orbit visibly stretches

    Drag drag_ = Drag::None;
    bool touchGesture_ = false;  // a pinch or pan has started and not finished
    QPointF pressPosition_;
    KeplerianElements pressElements_;

    QWidget* fieldPanel_;
    KnobWidget* meanAnomalyKnob_;
    std::array<QDoubleSpinBox*, 6> fields_{};
};

}  // namespace leme::widgets
