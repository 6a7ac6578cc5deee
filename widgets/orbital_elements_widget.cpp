#include "orbital_elements_widget.h"

#include <QDoubleSpinBox>
#include <QGestureEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPanGesture>
#include <QPinchGesture>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <limits>

#include "knob_widget.h"
#include "vector_math.h"

namespace leme::widgets {

namespace {

constexpr double kMaximumEccentricity = 0.99;    // the drawing is of closed orbits
constexpr double kMinimumSemiMajorAxis = 100e3;  // m
constexpr double kEccentricityStep = 0.01;       // per wheel notch; Shift: a tenth
constexpr double kMarkerGrabRadius = 10.0;       // pixels
constexpr double kOrbitGrabDistance = 8.0;       // pixels
constexpr double kInclinationStripWidth = 70.0;
constexpr int kOrbitSamples = 240;

QDoubleSpinBox* makeField(QWidget* parent, const QString& name, double minimum, double maximum,
                          int decimals, const QString& suffix) {
    auto* field = new QDoubleSpinBox(parent);
    field->setObjectName(name);
    field->setRange(minimum, maximum);
    field->setDecimals(decimals);
    field->setSuffix(suffix);
    field->setKeyboardTracking(false);  // act on committed numbers only
    return field;
}

}  // namespace

OrbitalElementsWidget::OrbitalElementsWidget(QWidget* parent)
    : QWidget(parent),
      fieldPanel_(new QWidget(this)),
      meanAnomalyKnob_(new KnobWidget(fieldPanel_)) {
    // paintEvent fills the whole widget first: what lies behind it need not be painted.
    setAttribute(Qt::WA_OpaquePaintEvent);
    const QString degree = QStringLiteral("°");
    fields_ = {
        makeField(fieldPanel_, QStringLiteral("semiMajorAxis"), kMinimumSemiMajorAxis / 1e3, 1e9, 3,
                  QStringLiteral(" km")),
        makeField(fieldPanel_, QStringLiteral("eccentricity"), 0.0, kMaximumEccentricity, 6, {}),
        makeField(fieldPanel_, QStringLiteral("inclination"), 0.0, 180.0, 4, degree),
        makeField(fieldPanel_, QStringLiteral("raan"), 0.0, 360.0, 4, degree),
        makeField(fieldPanel_, QStringLiteral("argumentOfPerigee"), 0.0, 360.0, 4, degree),
        makeField(fieldPanel_, QStringLiteral("meanAnomaly"), 0.0, 360.0, 4, degree)};
    fields_[kEccentricity]->setSingleStep(0.01);
    for (Field wrapping : {kNode, kPerigee, kMeanAnomaly}) fields_[wrapping]->setWrapping(true);

    meanAnomalyKnob_->setObjectName(QStringLiteral("meanAnomalyKnob"));
    meanAnomalyKnob_->setRange(0.0, 360.0);
    meanAnomalyKnob_->setUnit(degree);
    meanAnomalyKnob_->setDecimals(1);
    meanAnomalyKnob_->setToolTip(tr("Mean anomaly"));
    meanAnomalyKnob_->setMinimumSize(110, 120);

    auto* grid = new QGridLayout();
    const QStringList names{tr("Semi-major axis a"), tr("Eccentricity e"),
                            tr("Inclination i"),     tr("RAAN Ω"),
                            tr("Arg. of perigee ω"), tr("Mean anomaly M")};
    for (int row = 0; row < 6; ++row) {
        grid->addWidget(new QLabel(names[row], fieldPanel_), row, 0);
        grid->addWidget(fields_[static_cast<std::size_t>(row)], row, 1);
        const auto field = static_cast<std::size_t>(row);
        connect(fields_[field], &QDoubleSpinBox::valueChanged, this,
                [this, field](double shown) { onFieldEdited(field, shown); });
    }
    auto* panelLayout = new QHBoxLayout(fieldPanel_);
    panelLayout->setContentsMargins(0, 0, 0, 0);
    panelLayout->addWidget(meanAnomalyKnob_);
    panelLayout->addLayout(grid, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);  // the orbit is painted above the knob and the fields
    layout->addWidget(fieldPanel_);

    connect(meanAnomalyKnob_, &KnobWidget::valueChanged, this, [this](double degreesValue) {
        KeplerianElements changed = elements_;
        changed.meanAnomaly = radians(degreesValue);
        applyUserEdit(changed);
    });
    connect(meanAnomalyKnob_, &KnobWidget::editingFinished, this,
            &OrbitalElementsWidget::editingFinished);

    setAttribute(Qt::WA_AcceptTouchEvents);
    grabGesture(Qt::PinchGesture);
    grabGesture(Qt::PanGesture);
    elements_ = fitted(elements_);
    showElements();
    connect(this, &OrbitalElementsWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

QList<ValueSignature> OrbitalElementsWidget::acceptedValues() {
    return {{ValueKind::DoubleArray, 6, {}}};
}

ModelSignature OrbitalElementsWidget::acceptedModel() {
    const ValueSignature length{ValueKind::Double, 1, {dimension::kLength}};
    const ValueSignature number{ValueKind::Double, 1, {dimension::kDimensionless}};
    return {{{{QStringLiteral("SemiMajorAxis")}, length},
             {{QStringLiteral("Eccentricity")}, number},
             {{QStringLiteral("Inclination")}, number},
             {{QStringLiteral("RAAN"), QStringLiteral("RightAscensionOfAscendingNode")}, number},
             {{QStringLiteral("ArgPerigee"), QStringLiteral("ArgumentOfPerigee")}, number},
             {{QStringLiteral("MeanAnomaly")}, number}},
            {QStringLiteral("UpdateStateVector")}};
}

bool OrbitalElementsWidget::isDragging() const {
    return drag_ != Drag::None || touchGesture_ || meanAnomalyKnob_->isDragging();
}

void OrbitalElementsWidget::setSteeringValue(const QList<double>& value) {
    std::array<double, 6> elements{};
    if (fromSteeringList(value, elements)) setValue(KeplerianElements::fromArray(elements));
}

KeplerianElements OrbitalElementsWidget::fitted(KeplerianElements elements) {
    elements.semiMajorAxis = std::max(elements.semiMajorAxis, kMinimumSemiMajorAxis);
    elements.eccentricity = std::clamp(elements.eccentricity, 0.0, kMaximumEccentricity);
    elements.inclination = std::clamp(elements.inclination, 0.0, std::numbers::pi);
    elements.rightAscensionOfAscendingNode = wrapTwoPi(elements.rightAscensionOfAscendingNode);
    elements.argumentOfPerigee = wrapTwoPi(elements.argumentOfPerigee);
    elements.meanAnomaly = wrapTwoPi(elements.meanAnomaly);
    return elements;
}

void OrbitalElementsWidget::setValue(const KeplerianElements& elements) {
    if (isDragging()) return;
    elements_ = fitted(elements);
    fitScale();
    showElements();
}

void OrbitalElementsWidget::applyUserEdit(const KeplerianElements& elements) {
    const KeplerianElements changed = fitted(elements);
    if (changed == elements_) return;
    elements_ = changed;
    if (!isDragging()) fitScale();
    showElements();
    Q_EMIT valueChanged(elements_);
}

void OrbitalElementsWidget::onFieldEdited(std::size_t field, double shown) {
    // Only the edited element changes: the others keep their full precision.
    std::array<double, 6> values = elements_.toArray();
    const std::array<double, 6> toSi{1e3,          1.0,          radians(1.0),
                                     radians(1.0), radians(1.0), radians(1.0)};
    values[field] = shown * toSi[field];
    applyUserEdit(KeplerianElements::fromArray(values));
    Q_EMIT editingFinished();
}

void OrbitalElementsWidget::showElements() {
    const std::array<double, 6> shown{
        elements_.semiMajorAxis / 1e3,        elements_.eccentricity,
        degrees(elements_.inclination),       degrees(elements_.rightAscensionOfAscendingNode),
        degrees(elements_.argumentOfPerigee), degrees(elements_.meanAnomaly)};
    for (std::size_t i = 0; i < 6; ++i) {
        const QSignalBlocker block(fields_[i]);
        fields_[i]->setValue(shown[i]);
    }
    {
        const QSignalBlocker block(meanAnomalyKnob_);
        meanAnomalyKnob_->setValue(degrees(elements_.meanAnomaly));
    }
    update();
}

QRectF OrbitalElementsWidget::orbitArea() const {
    const int bottom = fieldPanel_->isVisible() ? fieldPanel_->geometry().top() : height();
    return QRectF(0, 0, width() - kInclinationStripWidth, bottom).adjusted(8, 8, -6, -6);
}

QRectF OrbitalElementsWidget::inclinationArea() const {
    const QRectF orbit = orbitArea();
    return QRectF(orbit.right() + 6, orbit.top(), kInclinationStripWidth - 14, orbit.height());
}

QPointF OrbitalElementsWidget::focusPosition() const { return orbitArea().center(); }

void OrbitalElementsWidget::fitScale() {
    const QRectF area = orbitArea();
    const double apogee = elements_.semiMajorAxis * (1.0 + elements_.eccentricity);
    const double perigee = elements_.semiMajorAxis * (1.0 - elements_.eccentricity);
    // The apogee within the view; for very eccentric orbits the Earth may shrink to a dot.
    pixelsPerMetre_ = 0.46 * std::min(area.width(), area.height()) / std::max(apogee, perigee);
}

void OrbitalElementsWidget::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    if (!isDragging()) fitScale();
}

QPointF OrbitalElementsWidget::pointOnOrbit(double trueAnomaly) const {
    const double r = orbitRadius(elements_, trueAnomaly) * pixelsPerMetre_;
    const double angle =
        elements_.rightAscensionOfAscendingNode + elements_.argumentOfPerigee + trueAnomaly;
    return focusPosition() + QPointF(r * std::cos(angle), -r * std::sin(angle));
}

QPointF OrbitalElementsWidget::ascendingNodePosition() const {
    return pointOnOrbit(-elements_.argumentOfPerigee);
}

double OrbitalElementsWidget::screenAngle(const QPointF& position) const {
    const QPointF d = position - focusPosition();
    return std::atan2(-d.y(), d.x());
}

double OrbitalElementsWidget::distanceToOrbit(const QPointF& position) const {
    double best = std::numeric_limits<double>::max();
    for (int i = 0; i < kOrbitSamples; ++i) {
        const QPointF d = pointOnOrbit(2.0 * std::numbers::pi * i / kOrbitSamples) - position;
        best = std::min(best, std::hypot(d.x(), d.y()));
    }
    return best;
}

void OrbitalElementsWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().window());
    const QRectF area = orbitArea();
    const QPointF focus = focusPosition();
    const QColor textColour = palette().windowText().color();
    painter.fillRect(area, QColor(18, 24, 40));

    // Reference direction (vernal equinox) to the right.
    painter.setPen(QPen(QColor(120, 130, 160), 1.0, Qt::DotLine));
    painter.drawLine(focus, QPointF(area.right(), focus.y()));
    painter.drawText(QRectF(area.right() - 22, focus.y() - 16, 20, 14), Qt::AlignRight,
                     QStringLiteral("♈"));

    const double earth = std::max(3.0, kEarthRadius * pixelsPerMetre_);
    QRadialGradient earthShade(focus + QPointF(-0.3 * earth, -0.3 * earth), 1.3 * earth);
    earthShade.setColorAt(0.0, QColor(120, 180, 255));
    earthShade.setColorAt(1.0, QColor(20, 60, 140));
    painter.setPen(Qt::NoPen);
    painter.setBrush(earthShade);
    painter.drawEllipse(focus, earth, earth);

    // The line of nodes, through the focus.
    const double node = elements_.rightAscensionOfAscendingNode;
    const double reach = 0.5 * std::hypot(area.width(), area.height());
    const QPointF nodeDirection(std::cos(node), -std::sin(node));
    painter.setPen(QPen(QColor(120, 200, 120), 1.0, Qt::DashLine));
    painter.drawLine(focus - reach * nodeDirection, focus + reach * nodeDirection);
    painter.setClipRect(area);

    QPainterPath orbit;
    for (int i = 0; i <= kOrbitSamples; ++i) {
        const QPointF p = pointOnOrbit(2.0 * std::numbers::pi * i / kOrbitSamples);
        if (i == 0)
            orbit.moveTo(p);
        else
            orbit.lineTo(p);
    }
    painter.setBrush(Qt::NoBrush);
    painter.setPen(
        QPen(drag_ == Drag::SemiMajorAxis ? QColor(255, 200, 80) : QColor(235, 235, 245), 2.0));
    painter.drawPath(orbit);

    // Apsides line from the focus to the perigee.
    const QPointF perigee = perigeePosition();
    painter.setPen(QPen(QColor(240, 140, 60), 1.0, Qt::DashLine));
    painter.drawLine(focus, perigee);
    painter.setPen(QPen(QColor(255, 255, 255), 1.2));
    painter.setBrush(QColor(240, 140, 60));
    painter.drawEllipse(perigee, 6.0, 6.0);
    painter.setBrush(QColor(120, 200, 120));
    const QPointF ascendingNode = ascendingNodePosition();
    painter.drawRect(QRectF(ascendingNode - QPointF(5, 5), QSizeF(10, 10)));

    const QPointF satellite =
        pointOnOrbit(trueAnomalyFromMean(elements_.meanAnomaly, elements_.eccentricity));
    painter.setBrush(QColor(255, 230, 80));
    painter.drawEllipse(satellite, 4.5, 4.5);
    painter.setPen(QColor(220, 225, 235));
    painter.drawText(perigee + QPointF(8, -6), tr("perigee"));
    painter.drawText(ascendingNode + QPointF(8, 14), tr("☊ node"));
    painter.drawText(QRectF(area.left() + 6, area.top() + 4, area.width() - 12, 16), Qt::AlignLeft,
                     tr("a %1 km   e %2")
                         .arg(elements_.semiMajorAxis / 1e3, 0, 'f', 1)
                         .arg(elements_.eccentricity, 0, 'f', 4));
    painter.setClipping(false);

    // Edge-on strip: the equator and the orbital plane tilted by the inclination.
    const QRectF strip = inclinationArea();
    painter.setPen(QPen(QColor(90, 95, 110), 1.0));
    painter.setBrush(QColor(230, 233, 240));
    painter.drawRoundedRect(strip, 6, 6);
    const QPointF stripCentre = strip.center();
    const double half = 0.42 * strip.width();
    painter.setPen(QPen(QColor(40, 70, 150), 1.0, Qt::DashLine));
    painter.drawLine(stripCentre - QPointF(half, 0), stripCentre + QPointF(half, 0));
    const QPointF tilt(half * std::cos(elements_.inclination),
                       -half * std::sin(elements_.inclination));
    painter.setPen(
        QPen(drag_ == Drag::Inclination ? QColor(235, 130, 0) : QColor(200, 60, 40), 2.5));
    painter.drawLine(stripCentre - tilt, stripCentre + tilt);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(40, 90, 190));
    painter.drawEllipse(stripCentre, 5.0, 5.0);
    painter.setPen(textColour);
    painter.drawText(QRectF(strip.left(), strip.top() + 4, strip.width(), 16), Qt::AlignCenter,
                     tr("i"));
    painter.drawText(QRectF(strip.left(), strip.bottom() - 20, strip.width(), 16), Qt::AlignCenter,
                     QStringLiteral("%1°").arg(degrees(elements_.inclination), 0, 'f', 1));
}

void OrbitalElementsWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const QPointF position = event->position();
    pressPosition_ = position;
    pressElements_ = elements_;
    auto near = [&](const QPointF& marker) {
        const QPointF d = marker - position;
        return std::hypot(d.x(), d.y()) <= kMarkerGrabRadius;
    };
    if (inclinationArea().contains(position))
        drag_ = Drag::Inclination;
    else if (!orbitArea().contains(position))
        return;
    else if (near(perigeePosition()))
        drag_ = Drag::Perigee;
    else if (near(ascendingNodePosition()))
        drag_ = Drag::Node;
    else if (distanceToOrbit(position) <= kOrbitGrabDistance)
        drag_ = Drag::SemiMajorAxis;
    else
        drag_ = Drag::Node;  // the background turns the whole orbit
    update();
}

void OrbitalElementsWidget::mouseMoveEvent(QMouseEvent* event) {
    if (drag_ == Drag::None) return;
    const QPointF position = event->position();
    KeplerianElements changed = pressElements_;
    const double turned =
        std::remainder(screenAngle(position) - screenAngle(pressPosition_), 2.0 * std::numbers::pi);
    switch (drag_) {
        case Drag::SemiMajorAxis: {
            const QPointF from = pressPosition_ - focusPosition();
            const QPointF to = position - focusPosition();
            const double fromLength = std::max(1.0, std::hypot(from.x(), from.y()));
            changed.semiMajorAxis *= std::hypot(to.x(), to.y()) / fromLength;
            break;
        }
        case Drag::Perigee:
            changed.argumentOfPerigee += turned;
            break;
        case Drag::Node:
            changed.rightAscensionOfAscendingNode += turned;
            break;
        case Drag::Inclination:
            changed.inclination +=
                (pressPosition_.y() - position.y()) / inclinationArea().height() * std::numbers::pi;
            break;
        case Drag::None:
            break;
    }
    applyUserEdit(changed);
}

void OrbitalElementsWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || drag_ == Drag::None) return;
    drag_ = Drag::None;
    fitScale();
    update();
    Q_EMIT editingFinished();
}

void OrbitalElementsWidget::wheelEvent(QWheelEvent* event) {
    const QPoint delta = event->angleDelta();
    const int notches120 = delta.y() != 0 ? delta.y() : delta.x();
    if (notches120 == 0 || !orbitArea().contains(event->position())) return;
    const bool fine = event->modifiers().testFlag(Qt::ShiftModifier);
    KeplerianElements changed = elements_;
    changed.eccentricity += (fine ? 0.1 : 1.0) * kEccentricityStep * notches120 / 120.0;
    applyUserEdit(changed);
    Q_EMIT editingFinished();
    event->accept();
}

bool OrbitalElementsWidget::event(QEvent* event) {
    if (event->type() == QEvent::Gesture) return handleGesture(static_cast<QGestureEvent*>(event));
    return QWidget::event(event);
}

bool OrbitalElementsWidget::handleGesture(QGestureEvent* event) {
    KeplerianElements changed = elements_;
    bool finished = false;
    if (auto* pinch = static_cast<QPinchGesture*>(event->gesture(Qt::PinchGesture))) {
        // Pinch out enlarges the orbit; turning the two fingers turns the line of nodes. Qt's
        // pinch angle grows clockwise on screen, the drawing's angles counter-clockwise.
        changed.semiMajorAxis *= pinch->scaleFactor();
        changed.rightAscensionOfAscendingNode -=
            radians(pinch->rotationAngle() - pinch->lastRotationAngle());
        finished = pinch->state() == Qt::GestureFinished;
        event->accept(pinch);
    }
    if (auto* pan = static_cast<QPanGesture*>(event->gesture(Qt::PanGesture))) {
        changed.inclination -=
            pan->delta().y() / std::max(1.0, inclinationArea().height()) * std::numbers::pi;
        finished = finished || pan->state() == Qt::GestureFinished;
        event->accept(pan);
    }
    touchGesture_ = !finished;
    applyUserEdit(changed);
    if (finished) Q_EMIT editingFinished();
    return true;
}

}  // namespace leme::widgets
