#pragma once
// Mouse control of a 3D view's camera, as Qt 3D's QOrbitCameraController gives it in a
// Qt3DWindow (whose input aspect cannot reach a view rendered on another thread): the right
// button orbits about the view centre, the left button moves the camera and its centre, both
// buttons or the wheel move it nearer or farther. The view calls it with its scene held.

#include <QObject>
#include <QPointF>

class QMouseEvent;
class QWheelEvent;

namespace Qt3DRender {
class QCamera;
}

namespace leme::views {

class CameraController : public QObject {
    Q_OBJECT
  public:
    static constexpr float kNearestDistance = 0.1f;  // scene units from the view centre

    explicit CameraController(Qt3DRender::QCamera* camera, QObject* parent = nullptr);

    void setEnabled(bool enabled);
    bool enabled() const { return enabled_; }
    // What a drag across the view's whole height does: scene units moved, degrees turned.
    void setSpeeds(float linear, float look);

    // True when the event moved the camera; `height` is the view's height in logical pixels.
    bool mousePress(const QMouseEvent& event);
    bool mouseMove(const QMouseEvent& event, int height);
    bool mouseRelease(const QMouseEvent& event);
    bool wheel(const QWheelEvent& event);

  private:
    Qt3DRender::QCamera* camera_;
    bool enabled_ = true;
    float linearSpeed_ = 10.0f;
    float lookSpeed_ = 180.0f;
    QPointF last_;
    Qt::MouseButtons buttons_;
};

}  // namespace leme::views
