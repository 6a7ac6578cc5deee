#pragma once

// Sets the Sun distance by irradiance (thesis C.2, Fig C.5b, Fig 6.13): the solar irradiance
// 1361 W/m^2 x (1 AU / r)^2 over a year is plotted with the 1310-1405 W/m^2 band; click or
// drag to pick a level, or type it. Emits the distance from the Sun (m) that gives that level.

#include <QDate>
#include <QWidget>
#include <vector>

#include "steering_value.h"

class QDoubleSpinBox;
class QLabel;

namespace leme::widgets {

class IrradianceWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging)
  public:
    explicit IrradianceWidget(QWidget* parent = nullptr);

    /// A distance: double, length.
    static QList<ValueSignature> acceptedValues();

    /// The thesis's band of expected levels within a year (Fig 6.13).
    static constexpr double kBandLow = 1310.0;
    static constexpr double kBandHigh = 1405.0;
    /// Levels that can be picked (the plotted range).
    static constexpr double kLevelMinimum = 1300.0;
    static constexpr double kLevelMaximum = 1420.0;

    int year() const { return year_; }
    void setYear(int year);

    /// Irradiance at 12:00 UTC on each day of the year (W/m^2), January 1st first.
    const std::vector<double>& dailyIrradiance() const { return daily_; }

    /// Distance from the Sun in metres.
    double value() const;
    double level() const { return level_; }
    /// Days of the year on which the picked level is reached (usually two).
    QList<QDate> datesAtLevel() const;

    bool isDragging() const { return dragging_; }

    /// The steering contract (steering_value.h): the value as the distance (m).
    QList<double> steeringValue() const { return steeringList(value()); }
    void setSteeringValue(const QList<double>& value);
    QRectF plotArea() const;
    /// Screen height of a level in the plot.
    double yForLevel(double wattsPerSquareMetre) const;

    QSize sizeHint() const override { return {360, 300}; }
    QSize minimumSizeHint() const override { return {240, 200}; }

  public Q_SLOTS:
    /// Shows the distance (m) without emitting; ignored while the user drags.
    void setValue(double metres);
    void setLevel(double wattsPerSquareMetre);

  Q_SIGNALS:
    /// Distance from the Sun (m) for each level the user picks.
    void valueChanged(double metres);
    void levelChanged(double wattsPerSquareMetre);
    void editingFinished();
    void steeringValueChanged(const QList<double>& value);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

  private:
    void recompute();
    void applyUserLevel(double wattsPerSquareMetre);
    void showLevel();
    double levelForY(double y) const;

    int year_;
    std::vector<double> daily_;
    double level_ = 1361.0;
    bool dragging_ = false;

    QWidget* fieldPanel_;
    QDoubleSpinBox* levelField_;
    QLabel* readout_;
};

}  // namespace leme::widgets
