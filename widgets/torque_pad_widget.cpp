#include "torque_pad_widget.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>

#include "cached_disc.h"
#include "vector_math.h"

namespace leme::widgets {

namespace {
constexpr double kThirdAxisWidth = 34.0;
constexpr double kGap = 10.0;
}  // namespace

TorquePadWidget::TorquePadWidget(QWidget* parent)
    : QWidget(parent),
      fieldPanel_(new QWidget(this)),
      latch_(new QCheckBox(tr("Latch"), fieldPanel_)),
      readout_(new QLabel(fieldPanel_)) {
    // paintEvent fills the whole widget first: what lies behind it need not be painted.
    setAttribute(Qt::WA_OpaquePaintEvent);
    latch_->setObjectName(QStringLiteral("latch"));
    latch_->setToolTip(tr("Keep the torque after the mouse is released"));
    readout_->setObjectName(QStringLiteral("readout"));
    auto* row = new QHBoxLayout(fieldPanel_);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(readout_, 1);
    row->addWidget(latch_);
    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);  // the pad is painted above
    layout->addWidget(fieldPanel_);
    connect(latch_, &QCheckBox::toggled, this, [this](bool latched) {
        if (!latched && !isDragging()) applyUserEdit({0.0, 0.0, 0.0});
    });
    showReadout();
    connect(this, &TorquePadWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

void TorquePadWidget::setSteeringValue(const QList<double>& value) {
    Vec3 v;
    if (fromSteeringList(value, v)) setValue(v);
}

QList<ValueSignature> TorquePadWidget::acceptedValues() {
    return {{ValueKind::Vector3, 3, {dimension::kTorque}},
            {ValueKind::DoubleArray, 3, {dimension::kTorque}}};
}

void TorquePadWidget::setMaxTorque(double newtonMetres) {
    maxTorque_ = newtonMetres;
    update();
}

bool TorquePadWidget::isLatched() const { return latch_->isChecked(); }

void TorquePadWidget::setLatched(bool latched) {
    const QSignalBlocker block(latch_);
    latch_->setChecked(latched);
}

void TorquePadWidget::setAxisNames(const QStringList& names) {
    if (names.size() == 3) axisNames_ = names;
    showReadout();
}

void TorquePadWidget::setValue(const Vec3& torque) {
    if (isDragging()) return;
    value_ = torque;
    showReadout();
}

void TorquePadWidget::applyUserEdit(const Vec3& torque) {
    if (torque == value_) return;
    value_ = torque;
    showReadout();
    Q_EMIT valueChanged(value_);
}

void TorquePadWidget::showReadout() {
    readout_->setText(QStringLiteral("%1 %2  %3 %4  %5 %6 N·m")
                          .arg(axisNames_[0])
                          .arg(value_[0], 0, 'g', 3)
                          .arg(axisNames_[1])
                          .arg(value_[1], 0, 'g', 3)
                          .arg(axisNames_[2])
                          .arg(value_[2], 0, 'g', 3));
    update();
}

QRectF TorquePadWidget::padArea() const {
    const int bottom = fieldPanel_->isVisible() ? fieldPanel_->geometry().top() : height();
    const QRectF free =
        QRectF(0, 0, width() - kThirdAxisWidth - kGap, bottom).adjusted(8, 8, -4, -8);
    const double side = std::min(free.width(), free.height());
    return QRectF(free.left() + 0.5 * (free.width() - side),
                  free.top() + 0.5 * (free.height() - side), side, side);
}

QRectF TorquePadWidget::thirdAxisArea() const {
    const QRectF pad = padArea();
    return QRectF(pad.right() + kGap, pad.top(), kThirdAxisWidth, pad.height());
}

void TorquePadWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().window());
    const QRectF pad = padArea();
    const QPointF centre = pad.center();
    const double radius = 0.5 * pad.width();
    const QColor textColour = palette().windowText().color();

    drawCachedDisc(painter, centre, radius, QStringLiteral("pad"),
                   [](QPainter& into, const QPointF& c, double r) {
                       QRadialGradient well(c, r);
                       well.setColorAt(0.0, QColor(250, 250, 252));
                       well.setColorAt(1.0, QColor(205, 210, 222));
                       into.setPen(QPen(QColor(90, 95, 110), 1.5));
                       into.setBrush(well);
                       into.drawEllipse(c, r, r);
                   });
    painter.setPen(QPen(QColor(170, 175, 190), 1.0, Qt::DotLine));
    for (double fraction : {0.25, 0.5, 0.75})
        painter.drawEllipse(centre, fraction * radius, fraction * radius);
    painter.drawLine(QPointF(pad.left(), centre.y()), QPointF(pad.right(), centre.y()));
    painter.drawLine(QPointF(centre.x(), pad.top()), QPointF(centre.x(), pad.bottom()));
    painter.setPen(QColor(200, 40, 40));
    painter.drawText(QRectF(pad.right() - 40, centre.y() - 18, 38, 16), Qt::AlignRight,
                     QStringLiteral("+%1").arg(axisNames_[0]));
    painter.setPen(QColor(30, 150, 40));
    painter.drawText(QRectF(centre.x() + 4, pad.top() + 2, 40, 16), Qt::AlignLeft,
                     QStringLiteral("+%1").arg(axisNames_[1]));

    const QPointF tip =
        centre + QPointF(value_[0] / maxTorque_ * radius, -value_[1] / maxTorque_ * radius);
    const bool active = value_[0] != 0.0 || value_[1] != 0.0;
    if (active) {
        painter.setPen(QPen(QColor(235, 130, 0), 3.0, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(centre, tip);
    }
    painter.setPen(QPen(QColor(120, 60, 0), 1.5));
    painter.setBrush(isDragging() ? QColor(255, 200, 80) : QColor(255, 170, 40));
    painter.drawEllipse(tip, 8.0, 8.0);

    const QRectF bar = thirdAxisArea();
    painter.setPen(QPen(QColor(90, 95, 110), 1.2));
    painter.setBrush(QColor(225, 228, 236));
    painter.drawRoundedRect(bar, 6, 6);
    const double barCentre = bar.center().y();
    painter.drawLine(QPointF(bar.left(), barCentre), QPointF(bar.right(), barCentre));
    const double barLevel = barCentre - value_[2] / maxTorque_ * 0.5 * bar.height();
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(40, 70, 210));
    painter.drawRect(QRectF(QPointF(bar.left() + 6, std::min(barCentre, barLevel)),
                            QPointF(bar.right() - 6, std::max(barCentre, barLevel))));
    painter.setPen(QColor(40, 70, 210));
    painter.drawText(QRectF(bar.left(), bar.top() + 2, bar.width(), 16), Qt::AlignCenter,
                     QStringLiteral("+%1").arg(axisNames_[2]));
    painter.setPen(textColour);
    painter.drawText(QRectF(pad.left(), pad.bottom() - 16, pad.width(), 16), Qt::AlignLeft,
                     tr("max %1 N·m").arg(maxTorque_, 0, 'g', 3));
}

void TorquePadWidget::dragTo(const QPointF& position) {
    if (drag_ == Drag::Plane) {
        const QRectF pad = padArea();
        const double radius = 0.5 * pad.width();
        double x = (position.x() - pad.center().x()) / radius;
        double y = -(position.y() - pad.center().y()) / radius;
        const double length = std::hypot(x, y);
        if (length > 1.0) {  // beyond the rim: full torque in that direction
            x /= length;
            y /= length;
        }
        applyUserEdit({maxTorque_ * x, maxTorque_ * y, value_[2]});
    } else if (drag_ == Drag::ThirdAxis) {
        const QRectF bar = thirdAxisArea();
        const double z =
            std::clamp(-(position.y() - bar.center().y()) / (0.5 * bar.height()), -1.0, 1.0);
        applyUserEdit({value_[0], value_[1], maxTorque_ * z});
    }
}

void TorquePadWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const QPointF position = event->position();
    const QRectF pad = padArea();
    const QPointF offset = position - pad.center();
    if (std::hypot(offset.x(), offset.y()) <= 0.5 * pad.width())
        drag_ = Drag::Plane;
    else if (thirdAxisArea().contains(position))
        drag_ = Drag::ThirdAxis;
    else
        return;
    dragTo(position);
}

void TorquePadWidget::mouseMoveEvent(QMouseEvent* event) { dragTo(event->position()); }

void TorquePadWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !isDragging()) return;
    drag_ = Drag::None;
    if (!isLatched()) applyUserEdit({0.0, 0.0, 0.0});  // a spring: let go and the push stops
    update();
    Q_EMIT editingFinished();
}

}  // namespace leme::widgets
