#include "cached_disc.h"

#include <QPixmap>
#include <QPixmapCache>
#include <cmath>

namespace leme::widgets {

void drawCachedDisc(QPainter& painter, const QPointF& centre, double radius, const QString& kind,
                    const std::function<void(QPainter&, const QPointF&, double)>& draw) {
    // A pen a few pixels wide may stroke the rim: the pixmap has that margin all round.
    constexpr double kMargin = 3.0;
    const QPointF origin(std::floor(centre.x() - radius - kMargin),
                         std::floor(centre.y() - radius - kMargin));
    const QPointF inside = centre - origin;  // keeps the sub-pixel position exact
    const int side = static_cast<int>(std::ceil(2.0 * (radius + kMargin))) + 2;
    const qreal ratio = painter.device() ? painter.device()->devicePixelRatioF() : 1.0;
    const QString key = QStringLiteral("leme-disc-%1-%2-%3-%4-%5")
                            .arg(kind)
                            .arg(radius, 0, 'f', 2)
                            .arg(inside.x(), 0, 'f', 2)
                            .arg(inside.y(), 0, 'f', 2)
                            .arg(ratio, 0, 'f', 2);
    QPixmap disc;
    if (!QPixmapCache::find(key, &disc)) {
        disc = QPixmap(static_cast<int>(std::ceil(side * ratio)),
                       static_cast<int>(std::ceil(side * ratio)));
        disc.setDevicePixelRatio(ratio);
        disc.fill(Qt::transparent);
        QPainter into(&disc);
        into.setRenderHint(QPainter::Antialiasing);
        draw(into, inside, radius);
        into.end();
        QPixmapCache::insert(key, disc);
    }
    painter.drawPixmap(origin, disc);
}

}  // namespace leme::widgets
