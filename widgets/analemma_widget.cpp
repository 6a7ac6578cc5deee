#include "analemma_widget.h"

#include <QDateTimeEdit>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>
#include <limits>

#include "vector_math.h"

namespace leme::widgets {

namespace {
// Plot ranges: the equation of time stays within +-17 min and the declination within +-23.5°.
constexpr double kEquationOfTimeRange = 20.0;  // minutes either side
constexpr double kDeclinationRange = 28.0;     // degrees either side
}  // namespace

AnalemmaWidget::AnalemmaWidget(QWidget* parent)
    : QWidget(parent),
      year_(QDate::currentDate().year()),
      fieldPanel_(new QWidget(this)),
      dateTimeField_(new QDateTimeEdit(fieldPanel_)),
      readout_(new ReadoutLabel(fieldPanel_)) {
    // paintEvent fills the whole widget first: what lies behind it need not be painted.
    setAttribute(Qt::WA_OpaquePaintEvent);
    dateTimeField_->setObjectName(QStringLiteral("dateTime"));
    dateTimeField_->setTimeSpec(Qt::UTC);
    dateTimeField_->setDisplayFormat(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'"));
    dateTimeField_->setKeyboardTracking(false);
    readout_->setObjectName(QStringLiteral("readout"));

    auto* grid = new QGridLayout(fieldPanel_);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(new QLabel(tr("Date"), fieldPanel_), 0, 0);
    grid->addWidget(dateTimeField_, 0, 1);
    grid->addWidget(readout_, 1, 0, 1, 2, Qt::AlignLeft);
    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);  // the analemma is painted above the fields
    layout->addWidget(fieldPanel_);

    connect(dateTimeField_, &QDateTimeEdit::dateTimeChanged, this, [this](const QDateTime& typed) {
        applyUserEdit(typed.toUTC());
        Q_EMIT editingFinished();
    });
    dateTime_ = QDateTime(QDate(year_, 3, 20), timeOfDay_, Qt::UTC);
    recomputeCurve();
    showDateTime();
    connect(this, &AnalemmaWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

void AnalemmaWidget::setSteeringValue(const QList<double>& value) {
    Vec3 v;
    if (fromSteeringList(value, v)) setValue(v);
}

QList<ValueSignature> AnalemmaWidget::acceptedValues() {
    return {{ValueKind::Vector3, 3, {dimension::kLength}},
            {ValueKind::Vector3, 3, {dimension::kDimensionless}}};
}

void AnalemmaWidget::setYear(int year) {
    year_ = year;
    const QDate date = dateTime_.date();
    dateTime_ = QDateTime(QDate(year_, date.month(),
                                std::min(date.day(), QDate(year_, date.month(), 1).daysInMonth())),
                          timeOfDay_, Qt::UTC);
    recomputeCurve();
    showDateTime();
}

void AnalemmaWidget::setTimeOfDay(const QTime& utc) {
    timeOfDay_ = utc;
    dateTime_.setTime(timeOfDay_);
    recomputeCurve();
    showDateTime();
}

Vec3 AnalemmaWidget::value() const {
    const SunState s = sun();
    return (s.distance * kAstronomicalUnit) * s.direction;
}

void AnalemmaWidget::setDateTime(const QDateTime& utc) {
    if (dragging_) return;
    const QDateTime instant = utc.toUTC();
    dateTime_ = instant;
    if (instant.date().year() != year_ || instant.time() != timeOfDay_) {
        year_ = instant.date().year();
        timeOfDay_ = instant.time();
        recomputeCurve();
    }
    showDateTime();
}

void AnalemmaWidget::setValue(const Vec3& position) {
    if (dragging_ || norm(position) == 0.0) return;
    const Vec3 wanted = normalized(position);
    double bestCosine = -2.0;
    QDate best = dateTime_.date();
    for (const Sample& sample : curve_) {
        const double cosine =
            dot(wanted, sunAt(QDateTime(sample.date, timeOfDay_, Qt::UTC)).direction);
        if (cosine > bestCosine) {
            bestCosine = cosine;
            best = sample.date;
        }
    }
    dateTime_ = QDateTime(best, timeOfDay_, Qt::UTC);
    showDateTime();
}

void AnalemmaWidget::recomputeCurve() {
    curve_.clear();
    for (QDate day(year_, 1, 1); day.year() == year_; day = day.addDays(1)) {
        const SunState s = sunAt(QDateTime(day, timeOfDay_, Qt::UTC));
        curve_.push_back({day, s.equationOfTime, degrees(s.declination)});
    }
    update();
}

void AnalemmaWidget::applyUserEdit(const QDateTime& utc) {
    if (utc == dateTime_) return;
    const bool sameCurve = utc.date().year() == year_ && utc.time() == timeOfDay_;
    dateTime_ = utc;
    if (!sameCurve) {
        year_ = utc.date().year();
        timeOfDay_ = utc.time();
        recomputeCurve();
    }
    showDateTime();
    Q_EMIT dateTimeChanged(dateTime_);
    Q_EMIT valueChanged(value());
}

void AnalemmaWidget::showDateTime() {
    {
        const QSignalBlocker block(dateTimeField_);
        dateTimeField_->setDateTime(dateTime_);
    }
    const SunState s = sun();
    readout_->setReadout(tr("δ %1°   EoT %2 min   r %3 AU")
                             .arg(degrees(s.declination), 0, 'f', 2)
                             .arg(s.equationOfTime, 0, 'f', 2)
                             .arg(s.distance, 0, 'f', 5));
    update();
}

QRectF AnalemmaWidget::plotArea() const {
    const int bottom = fieldPanel_->isVisible() ? fieldPanel_->geometry().top() : height();
    return QRectF(0, 0, width(), bottom).adjusted(44, 12, -12, -34);
}

QPointF AnalemmaWidget::toScreen(double equationOfTime, double declinationDegrees) const {
    const QRectF area = plotArea();
    return {area.center().x() + equationOfTime / kEquationOfTimeRange * 0.5 * area.width(),
            area.center().y() - declinationDegrees / kDeclinationRange * 0.5 * area.height()};
}

QPointF AnalemmaWidget::pointForDate(const QDate& date) const {
    const SunState s = sunAt(QDateTime(date, timeOfDay_, Qt::UTC));
    return toScreen(s.equationOfTime, degrees(s.declination));
}

void AnalemmaWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().window());
    const QRectF area = plotArea();
    painter.fillRect(area, palette().base());

    // Grid: the equator and the tropics, and whole 5-minute steps of the equation of time.
    const QColor gridColour(200, 205, 215);
    const QColor textColour = palette().windowText().color();
    for (double declination : {-23.44, 0.0, 23.44}) {
        painter.setPen(QPen(gridColour, 1.0, declination == 0.0 ? Qt::SolidLine : Qt::DashLine));
        const double y = toScreen(0, declination).y();
        painter.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
        painter.setPen(textColour);
        painter.drawText(
            QRectF(0, y - 8, area.left() - 4, 16), Qt::AlignRight | Qt::AlignVCenter,
            QStringLiteral("%1°").arg(declination, 0, 'f', declination == 0.0 ? 0 : 1));
    }
    for (int minutes = -15; minutes <= 15; minutes += 5) {
        const double x = toScreen(minutes, 0).x();
        painter.setPen(QPen(gridColour, 1.0, minutes == 0 ? Qt::SolidLine : Qt::DotLine));
        painter.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        painter.setPen(textColour);
        painter.drawText(QRectF(x - 20, area.bottom() + 2, 40, 14), Qt::AlignCenter,
                         QString::number(minutes));
    }
    painter.drawText(QRectF(area.left(), area.bottom() + 17, area.width(), 14), Qt::AlignCenter,
                     tr("equation of time (min)"));

    QPainterPath path;
    for (std::size_t i = 0; i < curve_.size(); ++i) {
        const QPointF p = toScreen(curve_[i].equationOfTime, curve_[i].declination);
        if (i == 0)
            path.moveTo(p);
        else
            path.lineTo(p);
    }
    painter.setPen(QPen(QColor(40, 90, 170), 2.0));
    painter.drawPath(path);

    // The first of each month, labelled by its initial.
    painter.setFont(QFont(font().family(), std::max(6, font().pointSize() - 2)));
    for (int month = 1; month <= 12; ++month) {
        const QPointF p = pointForDate(QDate(year_, month, 1));
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(40, 90, 170));
        painter.drawEllipse(p, 2.5, 2.5);
        painter.setPen(textColour);
        const QString initial = QLocale::c().monthName(month, QLocale::ShortFormat).left(3);
        const double side = curve_.empty() || p.x() >= area.center().x() ? 6.0 : -30.0;
        painter.drawText(QPointF(p.x() + side, p.y() + 4), initial);
    }

    const QPointF sunPoint = pointForDate(dateTime_.date());
    QRadialGradient glow(sunPoint, 10.0);
    glow.setColorAt(0.0, QColor(255, 230, 80));
    glow.setColorAt(1.0, QColor(240, 140, 0));
    painter.setPen(QPen(QColor(160, 80, 0), 1.2));
    painter.setBrush(glow);
    painter.drawEllipse(sunPoint, 7.0, 7.0);
}

void AnalemmaWidget::pickNearest(const QPointF& position, bool continuing) {
    // While dragging, days far from the current one cost extra, so the pick follows the branch
    // the hand is on where the figure eight crosses itself.
    constexpr double kPixelsPerDayAway = 0.5;
    const QDate current = dateTime_.date();
    const auto daysInYear = static_cast<qint64>(curve_.size());
    double best = std::numeric_limits<double>::max();
    QDate bestDate;
    for (const Sample& sample : curve_) {
        const QPointF d = toScreen(sample.equationOfTime, sample.declination) - position;
        double cost = d.x() * d.x() + d.y() * d.y();
        if (continuing) {
            const qint64 apart = std::abs(current.daysTo(sample.date)) % daysInYear;
            const double away =
                kPixelsPerDayAway * static_cast<double>(std::min(apart, daysInYear - apart));
            cost += away * away;
        }
        if (cost < best) {
            best = cost;
            bestDate = sample.date;
        }
    }
    if (bestDate.isValid()) applyUserEdit(QDateTime(bestDate, timeOfDay_, Qt::UTC));
}

void AnalemmaWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !plotArea().contains(event->position())) return;
    dragging_ = true;
    pickNearest(event->position(), false);
}

void AnalemmaWidget::mouseMoveEvent(QMouseEvent* event) {
    if (dragging_) pickNearest(event->position(), true);
}

void AnalemmaWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return;
    dragging_ = false;
    Q_EMIT editingFinished();
}

}  // namespace leme::widgets
