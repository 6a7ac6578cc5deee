#include "view_test_support.h"

#include <QDir>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QTest>
#include <QVector2D>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "tests/gl_driver_pin.h"
#include "views/3d/scene_3d_widget.h"

namespace leme::views::test {

QString openGlProblem() {
    QSurfaceFormat format;
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QOpenGLContext context;
    context.setFormat(format);
    if (!context.create()) return QStringLiteral("no OpenGL context could be created");
    // The driver is loaded now: in a sanitizer build keep it to the end (tests/gl_driver_pin.h).
    leme::test::pinGlDriverLibraries();
    if (context.format().majorVersion() < 3 ||
        (context.format().majorVersion() == 3 && context.format().minorVersion() < 2))
        return QStringLiteral("OpenGL %1.%2 only; Qt 3D needs 3.2 core")
            .arg(context.format().majorVersion())
            .arg(context.format().minorVersion());
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!context.makeCurrent(&surface)) return QStringLiteral("the OpenGL context cannot be used");
    context.doneCurrent();
    return {};
}

QImage showAndCapture(Scene3DWidget& view, QSize size) {
    view.resize(size);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view, 10000)) return {};
    // The first frames may still hold half-loaded meshes and textures.
    for (int frame = 0; frame < 3; ++frame) {
        if (view.captureFrame().isNull()) return {};
    }
    return view.captureFrame();
}

QImage nextFrame(Scene3DWidget& view) {
    // Changes reach the render thread with the next frame; the one after shows them for sure.
    view.captureFrame();
    return view.captureFrame();
}

QString saveFrame(const QImage& frame, const QString& fileName) {
    const char* directory = std::getenv("LEME_VIEW_SCREENSHOTS");
    const QString path =
        QDir(directory != nullptr ? QString::fromLocal8Bit(directory) : QDir::tempPath())
            .filePath(fileName);
    frame.save(path, "PNG");
    return path;
}

bool nearColour(const QColor& a, const QColor& b, int tolerance) {
    return std::abs(a.red() - b.red()) <= tolerance &&
           std::abs(a.green() - b.green()) <= tolerance &&
           std::abs(a.blue() - b.blue()) <= tolerance;
}

int countPixels(const QImage& image, const QColor& colour, int tolerance) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (nearColour(image.pixelColor(x, y), colour, tolerance)) ++count;
    return count;
}

int pixelsThatDiffer(const QImage& a, const QImage& b, const QRect& area) {
    int count = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
            if (!nearColour(a.pixelColor(x, y), b.pixelColor(x, y), 10)) ++count;
    return count;
}

int countPixelsDifferentFrom(const QImage& image, const QColor& colour, int tolerance) {
    return image.width() * image.height() - countPixels(image, colour, tolerance);
}

int countPixelsNear(const QImage& image, const QLineF& segment, double radius, const QColor& colour,
                    int tolerance) {
    const QVector2D start(segment.p1());
    const QVector2D along(segment.p2() - segment.p1());
    const float lengthSquared = along.lengthSquared();
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QVector2D point(static_cast<float>(x), static_cast<float>(y));
            float t = lengthSquared > 0.0f
                          ? QVector2D::dotProduct(point - start, along) / lengthSquared
                          : 0.0f;
            t = std::clamp(t, 0.0f, 1.0f);
            if ((point - (start + t * along)).length() > radius) continue;
            if (nearColour(image.pixelColor(x, y), colour, tolerance)) ++count;
        }
    }
    return count;
}

}  // namespace leme::views::test
