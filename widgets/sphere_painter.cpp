#include "sphere_painter.h"

#include <QPainterPath>
#include <QRadialGradient>

#include "cached_disc.h"

namespace leme::widgets {

SpherePainter::SpherePainter(QPainter& painter, const OrthographicView& view, const QRectF& area)
    : painter_(painter), view_(view), area_(area) {}

void SpherePainter::drawShadedSphere() {
    const QPointF centre = OrthographicView::discCentre(area_);
    const double radius = OrthographicView::discRadius(area_);
    drawCachedDisc(painter_, centre, radius, QStringLiteral("sphere"),
                   [](QPainter& into, const QPointF& c, double r) {
                       // Light from the upper left, as a desk lamp: the highlight tells the
                       // front from the back.
                       QRadialGradient shade(c + QPointF(-0.35 * r, -0.4 * r), 1.4 * r);
                       shade.setColorAt(0.0, QColor(250, 252, 255));
                       shade.setColorAt(0.55, QColor(170, 190, 215));
                       shade.setColorAt(1.0, QColor(70, 90, 120));
                       into.setPen(QPen(QColor(60, 70, 90), 1.0));
                       into.setBrush(shade);
                       into.drawEllipse(c, r, r);
                   });
    painter_.setBrush(Qt::NoBrush);
}

void SpherePainter::drawGreatCircle(const Vec3& normal, const QColor& color) {
    const Vec3 n = normalized(normal);
    const Vec3 u = normalized(cross(n, std::abs(n[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0}));
    const Vec3 v = cross(n, u);
    constexpr int kSegments = 96;
    for (int i = 0; i < kSegments; ++i) {
        const double a0 = 2.0 * std::numbers::pi * i / kSegments;
        const double a1 = 2.0 * std::numbers::pi * (i + 1) / kSegments;
        const Vec3 p0 = std::cos(a0) * u + std::sin(a0) * v;
        const Vec3 p1 = std::cos(a1) * u + std::sin(a1) * v;
        const bool front = view_.depth(p0 + p1) >= 0.0;
        QColor segmentColor = color;
        if (!front) segmentColor.setAlphaF(0.25f);
        painter_.setPen(QPen(segmentColor, front ? 1.2 : 1.0, front ? Qt::SolidLine : Qt::DotLine));
        painter_.drawLine(view_.project(p0, area_), view_.project(p1, area_));
    }
}

void SpherePainter::drawArrow(const Vec3& tip, const QColor& color, double width,
                              const QString& label) {
    const QPointF from = view_.project({0, 0, 0}, area_);
    const QPointF to = view_.project(tip, area_);
    const bool behind = view_.depth(tip) < 0.0;
    QColor lineColor = color;
    if (behind) lineColor.setAlphaF(0.55f);
    painter_.setPen(QPen(lineColor, width, behind ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap));
    painter_.drawLine(from, to);

    const QLineF shaft(to, from);
    if (shaft.length() > 4.0) {
        const double headLength = std::min(12.0, 0.35 * shaft.length());
        QLineF left = shaft;
        left.setLength(headLength);
        left.setAngle(shaft.angle() + 22.0);
        QLineF right = shaft;
        right.setLength(headLength);
        right.setAngle(shaft.angle() - 22.0);
        QPainterPath head;
        head.moveTo(to);
        head.lineTo(left.p2());
        head.lineTo(right.p2());
        head.closeSubpath();
        painter_.setPen(Qt::NoPen);
        painter_.setBrush(lineColor);
        painter_.drawPath(head);
        painter_.setBrush(Qt::NoBrush);
    }
    if (!label.isEmpty()) {
        painter_.setPen(lineColor);
        const QPointF outward = to - from;
        const double length = std::max(1.0, std::hypot(outward.x(), outward.y()));
        const QPointF anchor = to + 12.0 / length * outward;
        painter_.drawText(QRectF(anchor - QPointF(20, 9), QSizeF(40, 18)), Qt::AlignCenter, label);
    }
}

}  // namespace leme::widgets
