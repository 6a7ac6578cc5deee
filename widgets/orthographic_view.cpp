#include "orthographic_view.h"

namespace leme::widgets {

OrthographicView::OrthographicView(double azimuthDegrees, double elevationDegrees)
    : azimuth_(azimuthDegrees), elevation_(elevationDegrees) {
    update();
}

void OrthographicView::orbit(double azimuthDegrees, double elevationDegrees) {
    azimuth_ = std::remainder(azimuth_ + azimuthDegrees, 360.0);
    elevation_ = std::clamp(elevation_ + elevationDegrees, -89.0, 89.0);
    update();
}

void OrthographicView::update() {
    towardCamera_ = directionFromAngles(radians(azimuth_), radians(elevation_));
    right_ = normalized(cross({0.0, 0.0, 1.0}, towardCamera_), {0.0, 1.0, 0.0});
    up_ = cross(towardCamera_, right_);
}

double OrthographicView::discRadius(const QRectF& area) {
    return 0.5 * std::min(area.width(), area.height());
}

QPointF OrthographicView::project(const Vec3& point, const QRectF& area) const {
    const double radius = discRadius(area);
    const QPointF centre = discCentre(area);
    return {centre.x() + radius * dot(point, right_), centre.y() - radius * dot(point, up_)};
}

Vec3 OrthographicView::pointOnSphere(const QPointF& position, const QRectF& area,
                                     bool behind) const {
    const double radius = discRadius(area);
    const QPointF centre = discCentre(area);
    double a = (position.x() - centre.x()) / radius;
    double b = -(position.y() - centre.y()) / radius;
    const double planar = a * a + b * b;
    double front = 0.0;
    if (planar > 1.0) {
        const double scaleToRim = 1.0 / std::sqrt(planar);
        a *= scaleToRim;
        b *= scaleToRim;
    } else {
        front = (behind ? -1.0 : 1.0) * std::sqrt(1.0 - planar);
    }
    return normalized(a * right_ + b * up_ + front * towardCamera_);
}

}  // namespace leme::widgets
