#include "vector3d_widget.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>
#include <cmath>

#include "sphere_painter.h"

namespace leme::widgets {

namespace {

constexpr double kTipGrabRadius = 12.0;  // pixels: a forgiving target for the arrow tip
constexpr double kViewDegreesPerPixel = 0.5;

QDoubleSpinBox* makeField(QWidget* parent, const QString& name, double minimum, double maximum,
                          int decimals, const QString& suffix) {
    auto* field = new QDoubleSpinBox(parent);
    field->setObjectName(name);
    field->setRange(minimum, maximum);
    field->setDecimals(decimals);
    field->setSuffix(suffix);
    // Steering acts on committed numbers, not on every keystroke of "123".
    field->setKeyboardTracking(false);
    return field;
}

}  // namespace

Vector3DWidget::Vector3DWidget(QWidget* parent)
    : QWidget(parent),
      fieldPanel_(new QWidget(this)),
      azimuthField_(
          makeField(fieldPanel_, QStringLiteral("azimuth"), -180.0, 180.0, 3, QStringLiteral("°"))),
      elevationField_(
          makeField(fieldPanel_, QStringLiteral("elevation"), -90.0, 90.0, 3, QStringLiteral("°"))),
      magnitudeField_(makeField(fieldPanel_, QStringLiteral("magnitude"), 0.0, 1e12, 6, QString())),
      scaleLabel_(new QLabel(fieldPanel_)),
      readout_(new ReadoutLabel(fieldPanel_)) {
    // paintEvent fills the whole widget first: what lies behind it need not be painted.
    setAttribute(Qt::WA_OpaquePaintEvent);
    azimuthField_->setWrapping(true);
    readout_->setObjectName(QStringLiteral("readout"));
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* grid = new QGridLayout(fieldPanel_);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(new QLabel(tr("Azimuth"), fieldPanel_), 0, 0);
    grid->addWidget(azimuthField_, 0, 1);
    grid->addWidget(new QLabel(tr("Elevation"), fieldPanel_), 1, 0);
    grid->addWidget(elevationField_, 1, 1);
    grid->addWidget(new QLabel(tr("Magnitude"), fieldPanel_), 2, 0);
    grid->addWidget(magnitudeField_, 2, 1);
    grid->addWidget(scaleLabel_, 2, 2);
    grid->addWidget(readout_, 3, 0, 1, 3, Qt::AlignLeft);

    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);  // the sphere is painted in the space above the fields
    layout->addWidget(fieldPanel_);

    for (QDoubleSpinBox* field : {azimuthField_, elevationField_, magnitudeField_})
        connect(field, &QDoubleSpinBox::valueChanged, this, &Vector3DWidget::onFieldEdited);
    setMouseTracking(false);
    setScale(1.0);
    connect(this, &Vector3DWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

void Vector3DWidget::setSteeringValue(const QList<double>& value) {
    Vec3 v;
    if (fromSteeringList(value, v)) setValue(v);
}

void Vector3DWidget::setSteeringField(const SteeringField& field) {
    steeringField_ = field;
    if (field.value.size() == 3) {
        const double length = std::hypot(field.value[0], field.value[1], field.value[2]);
        if (length > 0.0 && std::isfinite(length)) setScale(length, field.unit);
    }
}

QList<ValueSignature> Vector3DWidget::acceptedValues() {
    return {{ValueKind::Vector3, 3, {}}, {ValueKind::DoubleArray, 3, {}}};
}

void Vector3DWidget::setScale(double scale, const QString& unit) {
    scale_ = scale;
    unit_ = unit;
    value_ = (scale_ * magnitude_) * direction_;
    scaleLabel_->setText(QStringLiteral("× %1 %2").arg(scale_, 0, 'g', 6).arg(unit_).trimmed());
    showValueInFields();
    update();
}

void Vector3DWidget::setFrameLabels(const QStringList& axisNames, const QString& frameName) {
    if (axisNames.size() == 3) axisNames_ = axisNames;
    frameName_ = frameName;
    update();
}

void Vector3DWidget::setValue(const Vec3& value) {
    if (isDragging()) return;  // the user's hand wins over the live field
    value_ = value;
    const double length = norm(value);
    magnitude_ = scale_ != 0.0 ? length / scale_ : 0.0;
    if (length > 0.0) direction_ = normalized(value);
    showValueInFields();
    update();
}

void Vector3DWidget::applyUserEdit(const Vec3& direction, double magnitude) {
    const Vec3 newValue = (scale_ * magnitude) * direction;
    direction_ = direction;
    magnitude_ = magnitude;
    if (newValue == value_) return;
    value_ = newValue;
    showValueInFields();
    update();
    Q_EMIT valueChanged(value_);
}

void Vector3DWidget::onFieldEdited() {
    applyUserEdit(
        directionFromAngles(radians(azimuthField_->value()), radians(elevationField_->value())),
        magnitudeField_->value());
    Q_EMIT editingFinished();
}

void Vector3DWidget::showValueInFields() {
    const QSignalBlocker blockAzimuth(azimuthField_);
    const QSignalBlocker blockElevation(elevationField_);
    const QSignalBlocker blockMagnitude(magnitudeField_);
    // At the poles the azimuth is undefined: keep what the field shows.
    if (std::abs(direction_[2]) < 1.0 - 1e-12)
        azimuthField_->setValue(degrees(azimuthOf(direction_)));
    elevationField_->setValue(degrees(elevationOf(direction_)));
    magnitudeField_->setValue(magnitude_);
    readout_->setReadout(QStringLiteral("(%1, %2, %3) %4")
                             .arg(value_[0], 0, 'g', 7)
                             .arg(value_[1], 0, 'g', 7)
                             .arg(value_[2], 0, 'g', 7)
                             .arg(unit_)
                             .trimmed());
}

QRectF Vector3DWidget::sphereArea() const {
    const int bottom = fieldPanel_->isVisible() ? fieldPanel_->geometry().top() : height();
    return QRectF(0, 0, width(), bottom).adjusted(16, 16, -16, -8);
}

QPointF Vector3DWidget::tipPosition() const { return view_.project(direction_, sphereArea()); }

void Vector3DWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().window());
    const QRectF area = sphereArea();
    SpherePainter sphere(painter, view_, area);
    sphere.drawShadedSphere();
    sphere.drawGreatCircle({0, 0, 1}, QColor(40, 50, 70));
    sphere.drawGreatCircle({0, 1, 0}, QColor(90, 100, 120));
    sphere.drawGreatCircle({1, 0, 0}, QColor(90, 100, 120));
    sphere.drawArrow({1, 0, 0}, QColor(200, 40, 40), 1.5, axisNames_[0]);
    sphere.drawArrow({0, 1, 0}, QColor(30, 150, 40), 1.5, axisNames_[1]);
    sphere.drawArrow({0, 0, 1}, QColor(40, 70, 210), 1.5, axisNames_[2]);
    sphere.drawArrow(direction_, QColor(235, 130, 0), 3.5);

    const QPointF tip = tipPosition();
    painter.setPen(QPen(QColor(120, 60, 0), 1.5));
    painter.setBrush(isDragging() ? QColor(255, 200, 80) : QColor(255, 170, 40));
    painter.drawEllipse(tip, 6.0, 6.0);

    if (!frameName_.isEmpty()) {
        painter.setPen(palette().windowText().color());
        painter.drawText(QPointF(6, 14), frameName_);
    }
}

void Vector3DWidget::mousePressEvent(QMouseEvent* event) {
    const QPointF position = event->position();
    lastPosition_ = position;
    const bool orbitView =
        event->button() == Qt::RightButton ||
        (event->button() == Qt::LeftButton && event->modifiers().testFlag(Qt::ControlModifier));
    if (orbitView) {
        drag_ = Drag::View;
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    const QRectF area = sphereArea();
    const QPointF offset = position - tipPosition();
    const bool onTip = std::hypot(offset.x(), offset.y()) <= kTipGrabRadius;
    const QPointF centre = OrthographicView::discCentre(area);
    const bool onDisc = std::hypot(position.x() - centre.x(), position.y() - centre.y()) <=
                        OrthographicView::discRadius(area);
    if (!onTip && !onDisc) return;
    drag_ = Drag::Tip;
    // A tip grabbed behind the sphere stays on the far side while it is dragged.
    dragBehind_ = onTip && view_.depth(direction_) < 0.0;
    if (!onTip) applyUserEdit(view_.pointOnSphere(position, area), magnitude_);
    update();
}

void Vector3DWidget::mouseMoveEvent(QMouseEvent* event) {
    const QPointF position = event->position();
    if (drag_ == Drag::View) {
        const QPointF delta = position - lastPosition_;
        view_.orbit(-kViewDegreesPerPixel * delta.x(), kViewDegreesPerPixel * delta.y());
        update();
    } else if (drag_ == Drag::Tip) {
        applyUserEdit(view_.pointOnSphere(position, sphereArea(), dragBehind_), magnitude_);
    }
    lastPosition_ = position;
}

void Vector3DWidget::mouseReleaseEvent(QMouseEvent* /*event*/) {
    const bool wasEditing = drag_ == Drag::Tip;
    drag_ = Drag::None;
    update();
    if (wasEditing) Q_EMIT editingFinished();
}

}  // namespace leme::widgets
