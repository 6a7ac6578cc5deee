// The cached shaded disc (widgets/cached_disc.h) must look as the gradient painted directly
// would, wherever the disc's centre falls between pixels, and at a device pixel ratio of 2.
#include <QImage>
#include <QPainter>
#include <QRadialGradient>
#include <QTest>
#include <algorithm>

#include "widget_test_support.h"
#include "widgets/cached_disc.h"

using namespace leme::widgets;

namespace {

void paintDisc(QPainter& painter, const QPointF& centre, double radius) {
    QRadialGradient shade(centre + QPointF(-0.3 * radius, -0.3 * radius), 1.3 * radius);
    shade.setColorAt(0.0, QColor(245, 245, 248));
    shade.setColorAt(1.0, QColor(150, 155, 170));
    painter.setPen(QPen(QColor(70, 75, 90), 1.5));
    painter.setBrush(shade);
    painter.drawEllipse(centre, radius, radius);
}

QImage canvas(qreal ratio) {
    QImage image(static_cast<int>(120 * ratio), static_cast<int>(120 * ratio),
                 QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(ratio);
    image.fill(QColor(239, 239, 239));
    return image;
}

// The largest difference of one colour channel between two images of one size.
int largestDifference(const QImage& a, const QImage& b) {
    int largest = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y);
            const QRgb q = b.pixel(x, y);
            largest = std::max({largest, std::abs(qRed(p) - qRed(q)),
                                std::abs(qGreen(p) - qGreen(q)), std::abs(qBlue(p) - qBlue(q))});
        }
    }
    return largest;
}

}  // namespace

class CachedDiscTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void drawsAsTheDirectPaintAtAnyCentre_data() {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("ratio");
        QTest::newRow("whole pixels") << 60.0 << 60.0 << 1.0;
        QTest::newRow("between pixels") << 60.37 << 58.81 << 1.0;
        QTest::newRow("ratio 2") << 59.5 << 61.25 << 2.0;
    }
    void drawsAsTheDirectPaintAtAnyCentre() {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, ratio);
        const QPointF centre(x, y);
        const double radius = 41.3;
        QImage direct = canvas(ratio);
        {
            QPainter painter(&direct);
            painter.setRenderHint(QPainter::Antialiasing);
            paintDisc(painter, centre, radius);
        }
        // Twice: the first draw fills the cache, the second reads it.
        for (int pass = 0; pass < 2; ++pass) {
            QImage cached = canvas(ratio);
            {
                QPainter painter(&cached);
                painter.setRenderHint(QPainter::Antialiasing);
                drawCachedDisc(painter, centre, radius, QStringLiteral("test"), paintDisc);
            }
            // Blending a premultiplied pixmap rounds the antialiased rim by a unit or two.
            const int difference = largestDifference(direct, cached);
            QVERIFY2(difference <= 2, qPrintable(QString::number(difference)));
        }
    }
};

LEME_WIDGET_TEST(CachedDiscTest);
#include "test_cached_disc.moc"
