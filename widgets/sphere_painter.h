#pragma once

// Drawing of the shaded unit sphere shared by the vector and quaternion widgets: the sphere,
// great circles (the far half faint) and axes, all through an OrthographicView.

#include <QColor>
#include <QPainter>
#include <QString>

#include "orthographic_view.h"

namespace leme::widgets {

class SpherePainter {
  public:
    SpherePainter(QPainter& painter, const OrthographicView& view, const QRectF& area);

    void drawShadedSphere();

    /// The great circle perpendicular to `normal`; the half behind the sphere is drawn faint.
    void drawGreatCircle(const Vec3& normal, const QColor& color);

    /// A line from the centre to `tip` with an arrow head; dashed and faded when behind.
    void drawArrow(const Vec3& tip, const QColor& color, double width, const QString& label = {});

  private:
    QPainter& painter_;
    const OrthographicView& view_;
    QRectF area_;
};

}  // namespace leme::widgets
