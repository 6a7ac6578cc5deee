#include "views/3d/frame_surface.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

#include "views/3d/opengl_renderer.h"

namespace leme::views {

FrameSurface::FrameSurface(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);  // every pixel is the frame's (or the clear colour)
    setMouseTracking(false);
}

void FrameSurface::setFrame(const QImage& frame) {
    frame_ = frame;
    update();
}

QSize FrameSurface::pixelSize() const {
    const qreal ratio = devicePixelRatioF();
    return {std::max(1, static_cast<int>(std::lround(width() * ratio))),
            std::max(1, static_cast<int>(std::lround(height() * ratio)))};
}

void FrameSurface::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    if (frame_.isNull()) {
        painter.fillRect(rect(), palette().color(QPalette::Window).darker(300));
        if (!openGLIsAvailable()) {
            painter.setPen(palette().color(QPalette::BrightText));
            painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                             tr("No OpenGL: the 3D view is not available."));
        }
        return;
    }
    // Nearest pixels, not smoothed: a drawn line keeps its exact colour when stretched.
    painter.drawImage(rect(), frame_);
}

void FrameSurface::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    Q_EMIT resized();
}

}  // namespace leme::views
