#pragma once

// A boolean switch: click it, or press Space, to flip the value.

#include <QWidget>

#include "steering_value.h"

namespace leme::widgets {

class ToggleWidget : public QWidget {
    Q_OBJECT
    Q_PROPERTY(QList<double> steeringValue READ steeringValue WRITE setSteeringValue NOTIFY
                   steeringValueChanged USER true)
    Q_PROPERTY(bool dragging READ isDragging CONSTANT)
  public:
    explicit ToggleWidget(QWidget* parent = nullptr);

    /// A bool.
    static QList<ValueSignature> acceptedValues();

    bool value() const { return value_; }

    /// The steering contract (steering_value.h): the value as 0 or 1.
    QList<double> steeringValue() const { return steeringList(value_); }
    void setSteeringValue(const QList<double>& value);
    /// A toggle has no gesture: every change is final.
    bool isDragging() const { return false; }

    /// Text beside the switch for each state ("Eclipse" / "Sunlit"; "On" / "Off" by default).
    void setStateTexts(const QString& onText, const QString& offText);

    QSize sizeHint() const override;

  public Q_SLOTS:
    /// Shows `value` without emitting.
    void setValue(bool value);

  Q_SIGNALS:
    void valueChanged(bool value);
    void steeringValueChanged(const QList<double>& value);

  protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

  private:
    void toggleByUser();

    bool value_ = false;
    QString onText_;
    QString offText_;
};

}  // namespace leme::widgets
