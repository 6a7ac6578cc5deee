#pragma once
// Shared pieces of the 3D view tests: the OpenGL check (a missing GL fails the test, never skips
// it), showing a view and capturing one rendered frame, and pixel counts by colour.

#include <QColor>
#include <QImage>
#include <QLineF>
#include <QString>

namespace leme::views {
class Scene3DWidget;
}

namespace leme::views::test {

// An error message when no OpenGL 3.2 core context can be made, else empty.
QString openGlProblem();
// Shows the view at `size`, waits until it is exposed and has drawn a few frames, and returns one
// captured frame (null when none came).
QImage showAndCapture(Scene3DWidget& view, QSize size);
// The next frame of a view already shown.
QImage nextFrame(Scene3DWidget& view);
// Saves the frame as `fileName` in $LEME_VIEW_SCREENSHOTS (default: the temporary directory).
QString saveFrame(const QImage& frame, const QString& fileName);

bool nearColour(const QColor& a, const QColor& b, int tolerance);
int countPixels(const QImage& image, const QColor& colour, int tolerance);
int countPixelsDifferentFrom(const QImage& image, const QColor& colour, int tolerance);
// Pixels of `area` whose colours in `a` and `b` differ by more than 10 in a channel.
int pixelsThatDiffer(const QImage& a, const QImage& b, const QRect& area);
// Pixels of `colour` within `radius` of the segment.
int countPixelsNear(const QImage& image, const QLineF& segment, double radius, const QColor& colour,
                    int tolerance);

}  // namespace leme::views::test
