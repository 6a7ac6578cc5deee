#pragma once
// Holds a 3D view in a dock and answers for its frames: the screenshot mode and the first-screen
// test ask it for a fresh frame and wait for it (the view draws on its own thread, and
// QWidget::grab() shows whatever frame is on the screen).

#include <QImage>
#include <QWidget>

namespace leme::views {
class Scene3DWidget;
}

namespace leme::gui::views3d {

class View3DHolder : public QWidget {
    Q_OBJECT
  public:
    explicit View3DHolder(views::Scene3DWidget* view, QWidget* parent = nullptr);
    // The frame on the screen, as drawn; null before the first.
    QImage lastFrame() const;
    // Asks for a frame of the scene as it is now; frameCaptured() when it is on the screen.
    void captureNow();

  Q_SIGNALS:
    void frameCaptured();

  private:
    views::Scene3DWidget* view_;
};

}  // namespace leme::gui::views3d
