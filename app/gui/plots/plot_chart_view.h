#pragma once
// The chart of a plot, with the gestures of a scope: drag a rectangle to zoom into it, the wheel
// zooms the time axis about the cursor (with Ctrl the value axis), the middle button or
// Shift+drag pans, a right click zooms out. Any of these tells the plot to stop following the
// data (userMoved), until the plot's "Follow" is checked again.

#include <QChartView>
#include <QPoint>

namespace leme::gui::plots {

class PlotChartView : public QChartView {
    Q_OBJECT
  public:
    explicit PlotChartView(QChart* chart, QWidget* parent = nullptr);

  Q_SIGNALS:
    void userMoved();

  protected:
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

  private:
    bool panning_ = false;
    QPoint lastPan_;
};

}  // namespace leme::gui::plots
