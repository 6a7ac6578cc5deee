#include "views/3d/camera_controller.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <Qt3DRender/QCamera>
#include <algorithm>

namespace leme::views {

CameraController::CameraController(Qt3DRender::QCamera* camera, QObject* parent)
    : QObject(parent), camera_(camera) {}

void CameraController::setEnabled(bool enabled) {
    enabled_ = enabled;
    if (!enabled) buttons_ = Qt::NoButton;
}

void CameraController::setSpeeds(float linear, float look) {
    linearSpeed_ = linear;
    lookSpeed_ = look;
}

bool CameraController::mousePress(const QMouseEvent& event) {
    if (!enabled_) return false;
    buttons_ = event.buttons();
    last_ = event.position();
    return true;
}

bool CameraController::mouseRelease(const QMouseEvent& event) {
    buttons_ = event.buttons();
    last_ = event.position();
    return enabled_;
}

bool CameraController::mouseMove(const QMouseEvent& event, int height) {
    if (!enabled_ || buttons_ == Qt::NoButton) return false;
    const QPointF delta = event.position() - last_;
    last_ = event.position();
    // In fractions of the view's height, so a drag feels the same in a small dock or a large one.
    const float scale = 1.0f / static_cast<float>(std::max(1, height));
    const auto dx = static_cast<float>(delta.x()) * scale;
    const auto dy = static_cast<float>(delta.y()) * scale;
    const bool left = buttons_.testFlag(Qt::LeftButton);
    const bool right = buttons_.testFlag(Qt::RightButton);
    if (left && right) {
        const float distance = (camera_->viewCenter() - camera_->position()).length();
        const float step = std::min(dy * distance, distance - kNearestDistance);
        camera_->translate(QVector3D(0.0f, 0.0f, step),
                           Qt3DRender::QCamera::DontTranslateViewCenter);
    } else if (left) {
        camera_->translate(QVector3D(-dx * linearSpeed_, dy * linearSpeed_, 0.0f));
    } else if (right) {
        camera_->panAboutViewCenter(-dx * lookSpeed_, camera_->upVector());
        camera_->tiltAboutViewCenter(dy * lookSpeed_);
    }
    return true;
}

bool CameraController::wheel(const QWheelEvent& event) {
    if (!enabled_) return false;
    // One notch (120) takes a tenth of the distance to the centre, never past the nearest.
    const float notches = static_cast<float>(event.angleDelta().y()) / 120.0f;
    const float distance = (camera_->viewCenter() - camera_->position()).length();
    const float step = std::min(0.1f * notches * distance, distance - kNearestDistance);
    camera_->translate(QVector3D(0.0f, 0.0f, step), Qt3DRender::QCamera::DontTranslateViewCenter);
    return true;
}

}  // namespace leme::views
