#pragma once

// Places the Sun by date on its analemma (thesis C.2, Fig C.5a): the figure eight traced by the
// Sun's declination against the equation of time at one clock time on every day of a year.
// Click or drag along the curve to pick a day; the widget emits the instant and the Sun's
// geocentric position (m, mean equator and equinox of date) computed with sun_ephemeris.h.

#include <QDateTime>
#include <QWidget>
#include <vector>

#include "readout_label.h"
#include "steering_value.h"
#include "sun_ephemeris.h"

class QDateTimeEdit;
class QLabel;

namespace leme::widgets {

class AnalemmaWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging)
  public:
    explicit AnalemmaWidget(QWidget* parent = nullptr);

    /// A Sun position (Vector3, length) or direction (Vector3, dimensionless).
    static QList<ValueSignature> acceptedValues();

    int year() const { return year_; }
    void setYear(int year);
    /// UTC clock time at which the analemma is traced (12:00 by default).
    QTime timeOfDay() const { return timeOfDay_; }
    void setTimeOfDay(const QTime& utc);

    QDateTime dateTime() const { return dateTime_; }
    SunState sun() const { return sunAt(dateTime_); }
    /// Geocentric Sun position in metres.
    Vec3 value() const;

    bool isDragging() const { return dragging_; }

    /// The steering contract (steering_value.h): the value as the Sun position x, y, z (m).
    QList<double> steeringValue() const { return steeringList(value()); }
    void setSteeringValue(const QList<double>& value);

    /// Where the analemma is plotted, and the screen point of a day on it.
    QRectF plotArea() const;
    QPointF pointForDate(const QDate& date) const;

    QSize sizeHint() const override { return {300, 420}; }
    QSize minimumSizeHint() const override { return {200, 300}; }

  public Q_SLOTS:
    /// Shows the instant (switching year and clock time to it) without emitting; ignored while
    /// the user drags.
    void setDateTime(const QDateTime& utc);
    /// Shows the day whose Sun direction is nearest `position`, without emitting.
    void setValue(const leme::widgets::Vec3& position);

  Q_SIGNALS:
    void dateTimeChanged(const QDateTime& utc);
    /// Geocentric Sun position in metres, for each user pick.
    void valueChanged(const leme::widgets::Vec3& position);
    void editingFinished();
    void steeringValueChanged(const QList<double>& value);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

  private:
    struct Sample {
        QDate date;
        double equationOfTime;  // minutes
        double declination;     // degrees
    };

    void recomputeCurve();
    QPointF toScreen(double equationOfTime, double declinationDegrees) const;
    void pickNearest(const QPointF& position, bool continuing);
    void applyUserEdit(const QDateTime& utc);
    void showDateTime();

    int year_;
    QTime timeOfDay_{12, 0};
    QDateTime dateTime_;
    std::vector<Sample> curve_;
    bool dragging_ = false;

    QWidget* fieldPanel_;
    QDateTimeEdit* dateTimeField_;
    ReadoutLabel* readout_;  // at the frame rate
};

}  // namespace leme::widgets
