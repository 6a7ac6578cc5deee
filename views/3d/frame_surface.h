#pragma once
// Where a 3D view's frames appear: the latest frame its render thread drew, stretched over the
// widget (the scene is drawn smaller without a GPU, renderScale()). A plain widget, so a dock,
// QWidget::grab() and the screenshot mode see the picture as the user does.

#include <QImage>
#include <QWidget>

namespace leme::views {

class FrameSurface : public QWidget {
    Q_OBJECT
  public:
    explicit FrameSurface(QWidget* parent = nullptr);
    void setFrame(const QImage& frame);
    const QImage& frame() const { return frame_; }
    // The widget's size in device pixels: what a frame is drawn for.
    QSize pixelSize() const;

  Q_SIGNALS:
    void resized();

  protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    QImage frame_;
};

}  // namespace leme::views
