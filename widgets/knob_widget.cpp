#include "knob_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "cached_disc.h"

namespace leme::widgets {

namespace {
constexpr double kFineFactor = 0.1;  // Shift while dragging: ten times finer
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
}  // namespace

KnobWidget::KnobWidget(QWidget* parent) : QWidget(parent) {
    // paintEvent fills the whole widget first: what lies behind it need not be painted.
    setAttribute(Qt::WA_OpaquePaintEvent);
    setFocusPolicy(Qt::StrongFocus);
    setUnit(QStringLiteral("°"));
    connect(this, &KnobWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

void KnobWidget::setSteeringValue(const QList<double>& value) {
    if (value.size() == 1) setValue(value.front());
}

void KnobWidget::setSteeringField(const SteeringField& field) {
    steeringField_ = field;
    if (field.unit == QLatin1String("rad")) {
        setRange(0.0, 2.0 * std::numbers::pi);
        setSingleStep(0.01);
        setDecimals(3);
    } else if (field.isBounded()) {
        setRange(field.minimum, field.maximum);
        setWrapping(false);
    }
    setUnit(field.unit);
}

QList<ValueSignature> KnobWidget::acceptedValues() {
    return {{ValueKind::Double, 1, {}}, {ValueKind::Integer, 1, {}}};
}

double KnobWidget::fitted(double value) const {
    const double span = maximum_ - minimum_;
    if (!(span > 0.0)) return minimum_;
    if (!wrapping_) return std::clamp(value, minimum_, maximum_);
    double wrapped = std::fmod(value - minimum_, span);
    if (wrapped < 0.0) wrapped += span;
    // fmod can round a value just below the minimum up to exactly span.
    return wrapped >= span ? minimum_ : minimum_ + wrapped;
}

void KnobWidget::setRange(double minimum, double maximum) {
    minimum_ = std::min(minimum, maximum);
    maximum_ = std::max(minimum, maximum);
    value_ = fitted(value_);
    update();
}

void KnobWidget::setWrapping(bool wrapping) {
    wrapping_ = wrapping;
    value_ = fitted(value_);
    update();
}

void KnobWidget::setSingleStep(double step) {
    singleStep_ = step;
    if (!fineStepSet_) fineStep_ = step * kFineFactor;
}

void KnobWidget::setUnit(const QString& unit) {
    unit_ = unit;
    update();
}

void KnobWidget::setDecimals(int decimals) {
    decimals_ = decimals;
    update();
}

void KnobWidget::setValue(double value) {
    if (dragging_) return;
    value_ = fitted(value);
    update();
}

void KnobWidget::applyUserEdit(double value) {
    const double newValue = fitted(value);
    if (newValue == value_) return;
    value_ = newValue;
    update();
    Q_EMIT valueChanged(value_);
}

double KnobWidget::pointerAngle(double value) const {
    const double span = maximum_ - minimum_;
    if (!(span > 0.0)) return 0.0;
    if (wrapping_) {
        // Zero at 12 o'clock, as on a compass: 45 points at 45 whether the range is [0, 360)
        // or [-180, 180).
        const double angle = std::fmod(360.0 * fitted(value) / span, 360.0);
        return angle < 0.0 ? angle + 360.0 : angle;
    }
    return -150.0 + 300.0 * (fitted(value) - minimum_) / span;
}

QPointF KnobWidget::centre() const {
    return {0.5 * width(), 0.5 * (height() - fontMetrics().height())};
}

double KnobWidget::radius() const {
    return std::max(10.0, 0.5 * std::min<double>(width(), height() - fontMetrics().height()) - 6.0);
}

QPointF KnobWidget::pointAt(double angle, double fraction) const {
    const double a = angle / kDegreesPerRadian;
    const double r = fraction * radius();
    return centre() + QPointF(r * std::sin(a), -r * std::cos(a));
}

double KnobWidget::angleOf(const QPointF& position) const {
    const QPointF d = position - centre();
    return std::atan2(d.x(), -d.y()) * kDegreesPerRadian;
}

void KnobWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().window());
    const QPointF c = centre();
    const double r = radius();

    // Scale ticks: 12 around a wrapping dial, 11 over the 300-degree sweep otherwise.
    painter.setPen(QPen(palette().windowText().color(), 1.2));
    const int ticks = wrapping_ ? 12 : 11;
    for (int i = 0; i < ticks; ++i) {
        const double angle = wrapping_ ? 30.0 * i : -150.0 + 30.0 * i;
        const double a = angle / kDegreesPerRadian;
        const QPointF outward(std::sin(a), -std::cos(a));
        painter.drawLine(c + (r + 1.0) * outward, c + (r + 5.0) * outward);
    }

    drawCachedDisc(painter, c, r, QStringLiteral("knob"),
                   [](QPainter& into, const QPointF& at, double radius) {
                       QRadialGradient body(at + QPointF(-0.3 * radius, -0.3 * radius),
                                            1.3 * radius);
                       body.setColorAt(0.0, QColor(245, 245, 248));
                       body.setColorAt(1.0, QColor(150, 155, 170));
                       into.setPen(QPen(QColor(70, 75, 90), 1.5));
                       into.setBrush(body);
                       into.drawEllipse(at, radius, radius);
                   });

    // The travelled arc from zero (wrapping) or the minimum, so the position reads at a glance.
    const double pointer = pointerAngle(value_);
    const double span = maximum_ - minimum_;
    const double start = wrapping_ ? 0.0 : -150.0;
    const double travelled = wrapping_ && span > 0.0 ? 360.0 * value_ / span : pointer - start;
    painter.setPen(QPen(QColor(235, 130, 0), 4.0, Qt::SolidLine, Qt::FlatCap));
    painter.setBrush(Qt::NoBrush);
    const QRectF arcRect(c.x() - r + 4, c.y() - r + 4, 2 * r - 8, 2 * r - 8);
    // QPainter arcs are counter-clockwise from 3 o'clock in 1/16 degree.
    painter.drawArc(arcRect, static_cast<int>(std::lround((90.0 - start) * 16.0)),
                    static_cast<int>(std::lround(-travelled * 16.0)));

    painter.setPen(QPen(QColor(40, 40, 50), 3.0, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(pointAt(pointer, 0.25), pointAt(pointer, 0.85));
    painter.setPen(Qt::NoPen);
    painter.setBrush(hasFocus() ? QColor(235, 130, 0) : QColor(90, 95, 110));
    painter.drawEllipse(c, 4.0, 4.0);

    painter.setPen(palette().windowText().color());
    const QString separator = unit_ == QStringLiteral("°") ? QString() : QStringLiteral(" ");
    const QString readout = QString::number(value_, 'f', decimals_) + separator + unit_;
    painter.drawText(
        QRectF(0, height() - fontMetrics().height() - 2, width(), fontMetrics().height() + 2),
        Qt::AlignCenter, readout.trimmed());
}

void KnobWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    dragging_ = true;
    dragLastAngle_ = angleOf(event->position());
    dragValue_ = value_;
    update();
}

void KnobWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!dragging_) return;
    const double angle = angleOf(event->position());
    // The shortest way round from the last position: crossing 12 o'clock is a small step.
    const double turned = std::remainder(angle - dragLastAngle_, 360.0);
    dragLastAngle_ = angle;
    const bool fine = event->modifiers().testFlag(Qt::ShiftModifier);
    dragValue_ += turned / sweepDegrees() * (maximum_ - minimum_) * (fine ? kFineFactor : 1.0);
    if (!wrapping_) dragValue_ = std::clamp(dragValue_, minimum_, maximum_);
    applyUserEdit(dragValue_);
}

void KnobWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return;
    dragging_ = false;
    update();
    Q_EMIT editingFinished();
}

void KnobWidget::wheelEvent(QWheelEvent* event) {
    const QPoint delta = event->angleDelta();
    const int notches120 = delta.y() != 0 ? delta.y() : delta.x();  // Shift may turn it sideways
    if (notches120 == 0) return;
    const bool fine = event->modifiers().testFlag(Qt::ShiftModifier);
    applyUserEdit(value_ + (fine ? fineStep_ : singleStep_) * notches120 / 120.0);
    Q_EMIT editingFinished();
    event->accept();
}

void KnobWidget::keyPressEvent(QKeyEvent* event) {
    const bool fine = event->modifiers().testFlag(Qt::ShiftModifier);
    const double step = fine ? fineStep_ : singleStep_;
    double change = 0.0;
    switch (event->key()) {
        case Qt::Key_Up:
        case Qt::Key_Right:
            change = step;
            break;
        case Qt::Key_Down:
        case Qt::Key_Left:
            change = -step;
            break;
        case Qt::Key_PageUp:
            change = 10.0 * step;
            break;
        case Qt::Key_PageDown:
            change = -10.0 * step;
            break;
        default:
            QWidget::keyPressEvent(event);
            return;
    }
    applyUserEdit(value_ + change);
    Q_EMIT editingFinished();
}

}  // namespace leme::widgets
