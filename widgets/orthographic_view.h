#pragma once

// An orthographic camera looking at the unit sphere from a given azimuth and elevation, with Z
// up. The vector and quaternion widgets draw through it and turn mouse positions back into
// points on the sphere.

#include <QPointF>
#include <QRectF>

#include "vector_math.h"

namespace leme::widgets {

class OrthographicView {
  public:
    /// Camera direction in degrees: azimuth from +X towards +Y, elevation towards +Z.
    explicit OrthographicView(double azimuthDegrees = 35.0, double elevationDegrees = 25.0);

    /// Turn the camera (degrees); elevation stays within +-89 so "up" stays defined.
    void orbit(double azimuthDegrees, double elevationDegrees);

    double azimuthDegrees() const { return azimuth_; }
    double elevationDegrees() const { return elevation_; }

    Vec3 towardCamera() const { return towardCamera_; }
    Vec3 right() const { return right_; }
    Vec3 up() const { return up_; }

    /// Screen position of a point, the unit sphere filling the largest square centred in `area`.
    QPointF project(const Vec3& point, const QRectF& area) const;

    /// Positive in front of the sphere's centre (towards the camera), negative behind.
    double depth(const Vec3& point) const { return dot(point, towardCamera_); }

    /// The point of the sphere under a screen position, on the visible hemisphere (or the hidden
    /// one when `behind`); outside the disc, the nearest point on its rim.
    Vec3 pointOnSphere(const QPointF& position, const QRectF& area, bool behind = false) const;

    /// Centre and radius of the sphere's disc in `area`.
    static QPointF discCentre(const QRectF& area) { return area.center(); }
    static double discRadius(const QRectF& area);

  private:
    void update();

    double azimuth_;
    double elevation_;
    Vec3 towardCamera_{};
    Vec3 right_{};
    Vec3 up_{};
};

}  // namespace leme::widgets
