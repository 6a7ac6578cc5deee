#pragma once
// Holds a Qt 3D view in a dock and keeps its latest rendered frame (one capture a second while
// shown) painted underneath: the native GL window covers it on screen, but QWidget::grab() (the
// --screenshot mode) cannot see native windows and shows the frame instead of a blank dock.

#include <QImage>
#include <QWidget>

class QTimer;
namespace Qt3DRender {
class QRenderCaptureReply;
}

namespace leme::views {
class Scene3DWidget;
}

namespace leme::gui::views3d {

class View3DHolder : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kCaptureMs = 1000;
    View3DHolder(views::Scene3DWidget* view, QWidget* parent = nullptr);
    const QImage& lastFrame() const { return lastFrame_; }
    // Asks for a frame now (a screenshot wants the latest); frameCaptured() when it came.
    void captureNow();

  Q_SIGNALS:
    void frameCaptured();

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    void capture();

    views::Scene3DWidget* view_;
    QTimer* timer_;
    Qt3DRender::QRenderCaptureReply* pending_ = nullptr;
    QImage lastFrame_;
};

}  // namespace leme::gui::views3d
