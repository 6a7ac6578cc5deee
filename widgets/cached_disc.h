#pragma once

// A shaded disc (a sphere's gradient, a knob's body) drawn once into a pixmap and reused: a
// large radial gradient with antialiasing is most of such a widget's paint, and it only changes
// with the widget's size.

#include <QPainter>
#include <QPointF>
#include <QString>
#include <functional>

namespace leme::widgets {

// Draws, through `painter`, what `draw` paints of the disc of `radius` about `centre`, from a
// cache keyed by `kind`, the radius, the centre's sub-pixel offset and the device pixel ratio.
// `draw` paints into a pixmap about the centre it is given, with antialiasing on.
void drawCachedDisc(QPainter& painter, const QPointF& centre, double radius, const QString& kind,
                    const std::function<void(QPainter&, const QPointF&, double)>& draw);

}  // namespace leme::widgets
