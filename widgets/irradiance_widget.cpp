#include "irradiance_widget.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>
#include <algorithm>

#include "sun_ephemeris.h"

namespace leme::widgets {

IrradianceWidget::IrradianceWidget(QWidget* parent)
    : QWidget(parent),
      year_(QDate::currentDate().year()),
      fieldPanel_(new QWidget(this)),
      levelField_(new QDoubleSpinBox(fieldPanel_)),
      readout_(new QLabel(fieldPanel_)) {
    // paintEvent fills the whole widget first: what lies behind it need not be painted.
    setAttribute(Qt::WA_OpaquePaintEvent);
    levelField_->setObjectName(QStringLiteral("level"));
    levelField_->setRange(kLevelMinimum, kLevelMaximum);
    levelField_->setDecimals(2);
    levelField_->setSuffix(QStringLiteral(" W/m²"));
    levelField_->setKeyboardTracking(false);
    readout_->setObjectName(QStringLiteral("readout"));
    readout_->setWordWrap(true);

    auto* grid = new QGridLayout(fieldPanel_);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(new QLabel(tr("Irradiance"), fieldPanel_), 0, 0);
    grid->addWidget(levelField_, 0, 1);
    grid->addWidget(readout_, 1, 0, 1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);  // the profile is painted above the fields
    layout->addWidget(fieldPanel_);

    connect(levelField_, &QDoubleSpinBox::valueChanged, this, [this](double typed) {
        applyUserLevel(typed);
        Q_EMIT editingFinished();
    });
    recompute();
    connect(this, &IrradianceWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

void IrradianceWidget::setSteeringValue(const QList<double>& value) {
    if (value.size() == 1) setValue(value.front());
}

QList<ValueSignature> IrradianceWidget::acceptedValues() {
    return {{ValueKind::Double, 1, {dimension::kLength}}};
}

void IrradianceWidget::setYear(int year) {
    year_ = year;
    recompute();
}

void IrradianceWidget::recompute() {
    daily_.clear();
    for (QDate day(year_, 1, 1); day.year() == year_; day = day.addDays(1)) {
        const SunState sun = sunAt(QDateTime(day, QTime(12, 0), Qt::UTC));
        daily_.push_back(irradianceAtDistance(sun.distance * kAstronomicalUnit));
    }
    showLevel();
}

double IrradianceWidget::value() const { return distanceForIrradiance(level_); }

void IrradianceWidget::setValue(double metres) {
    if (dragging_ || !(metres > 0.0)) return;
    level_ = irradianceAtDistance(metres);
    showLevel();
}

void IrradianceWidget::setLevel(double wattsPerSquareMetre) {
    if (dragging_) return;
    level_ = std::clamp(wattsPerSquareMetre, kLevelMinimum, kLevelMaximum);
    showLevel();
}

void IrradianceWidget::applyUserLevel(double wattsPerSquareMetre) {
    const double level = std::clamp(wattsPerSquareMetre, kLevelMinimum, kLevelMaximum);
    if (level == level_) return;
    level_ = level;
    showLevel();
    Q_EMIT levelChanged(level_);
    Q_EMIT valueChanged(value());
}

QList<QDate> IrradianceWidget::datesAtLevel() const {
    QList<QDate> dates;
    for (std::size_t i = 0; i < daily_.size(); ++i) {
        const double here = daily_[i];
        const double next = daily_[(i + 1) % daily_.size()];
        if ((here - level_) * (next - level_) <= 0.0 && here != next)
            dates << QDate(year_, 1, 1).addDays(static_cast<qint64>(i));
    }
    return dates;
}

void IrradianceWidget::showLevel() {
    {
        const QSignalBlocker block(levelField_);
        levelField_->setValue(level_);
    }
    QStringList dates;
    for (const QDate& date : datesAtLevel()) dates << date.toString(QStringLiteral("d MMM"));
    const double metres = value();
    readout_->setText(
        tr("r = %1 AU (%2 m)%3")
            .arg(metres / kAstronomicalUnit, 0, 'f', 5)
            .arg(metres, 0, 'g', 6)
            .arg(dates.isEmpty() ? QString() : tr(", reached on ") + dates.join(tr(" and "))));
    update();
}

QRectF IrradianceWidget::plotArea() const {
    const int bottom = fieldPanel_->isVisible() ? fieldPanel_->geometry().top() : height();
    return QRectF(0, 0, width(), bottom).adjusted(48, 10, -10, -22);
}

double IrradianceWidget::yForLevel(double wattsPerSquareMetre) const {
    const QRectF area = plotArea();
    return area.bottom() -
           (wattsPerSquareMetre - kLevelMinimum) / (kLevelMaximum - kLevelMinimum) * area.height();
}

double IrradianceWidget::levelForY(double y) const {
    const QRectF area = plotArea();
    return kLevelMinimum + (area.bottom() - y) / area.height() * (kLevelMaximum - kLevelMinimum);
}

void IrradianceWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().window());
    const QRectF area = plotArea();
    painter.fillRect(area, palette().base());
    const QColor textColour = palette().windowText().color();

    // The thesis's band of expected levels.
    const QRectF band(area.left(), yForLevel(kBandHigh), area.width(),
                      yForLevel(kBandLow) - yForLevel(kBandHigh));
    painter.fillRect(band, QColor(255, 220, 120, 70));

    for (int level = 1300; level <= 1420; level += 20) {
        const double y = yForLevel(level);
        painter.setPen(QPen(QColor(205, 210, 220), 1.0, Qt::DotLine));
        painter.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
        painter.setPen(textColour);
        painter.drawText(QRectF(0, y - 8, area.left() - 4, 16), Qt::AlignRight | Qt::AlignVCenter,
                         QString::number(level));
    }
    const double days = static_cast<double>(std::max<std::size_t>(daily_.size(), 1));
    for (int month = 1; month <= 12; ++month) {
        const double x =
            area.left() + static_cast<double>(QDate(year_, 1, 1).daysTo(QDate(year_, month, 1))) /
                              days * area.width();
        painter.setPen(QPen(QColor(205, 210, 220), 1.0, Qt::DotLine));
        painter.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        painter.setPen(textColour);
        painter.drawText(QRectF(x, area.bottom() + 2, area.width() / 12.0, 16), Qt::AlignCenter,
                         QLocale::c().monthName(month, QLocale::ShortFormat).left(1));
    }

    QPainterPath profile;
    for (std::size_t i = 0; i < daily_.size(); ++i) {
        const QPointF p(area.left() + static_cast<double>(i) / days * area.width(),
                        yForLevel(daily_[i]));
        if (i == 0)
            profile.moveTo(p);
        else
            profile.lineTo(p);
    }
    painter.setPen(QPen(QColor(220, 110, 0), 2.0));
    painter.drawPath(profile);

    const double y = yForLevel(level_);
    painter.setPen(QPen(QColor(40, 90, 170), 2.0, Qt::DashLine));
    painter.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(40, 90, 170));
    for (const QDate& date : datesAtLevel())
        painter.drawEllipse(
            QPointF(area.left() +
                        static_cast<double>(QDate(year_, 1, 1).daysTo(date)) / days * area.width(),
                    y),
            4.0, 4.0);
    painter.setPen(QColor(40, 90, 170));
    painter.drawText(QRectF(area.left() + 4, y - 18, area.width() - 8, 16), Qt::AlignRight,
                     QStringLiteral("%1 W/m²").arg(level_, 0, 'f', 1));
    painter.setPen(QPen(QColor(120, 125, 140), 1.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(area);
}

void IrradianceWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !plotArea().contains(event->position())) return;
    dragging_ = true;
    applyUserLevel(levelForY(event->position().y()));
}

void IrradianceWidget::mouseMoveEvent(QMouseEvent* event) {
    if (dragging_) applyUserLevel(levelForY(event->position().y()));
}

void IrradianceWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return;
    dragging_ = false;
    Q_EMIT editingFinished();
}

}  // namespace leme::widgets
