#include "app/gui/share/qr_code.h"

#include <qrencode.h>

#include <memory>

namespace leme::gui::share {

QImage qrCodeImage(const QString& text, int scale) {
    const QByteArray bytes = text.toUtf8();
    std::unique_ptr<QRcode, decltype(&QRcode_free)> code(
        QRcode_encodeString(bytes.constData(), 0, QR_ECLEVEL_M, QR_MODE_8, 1), &QRcode_free);
    if (!code) return {};
    constexpr int kQuietZone = 4;
    const int size = code->width + 2 * kQuietZone;
    QImage image(size * scale, size * scale, QImage::Format_RGB32);
    image.fill(Qt::white);
    for (int y = 0; y < code->width; ++y) {
        for (int x = 0; x < code->width; ++x) {
            // Bit 0 of each module's byte says whether it is dark.
            if (!(code->data[y * code->width + x] & 1)) continue;
            for (int dy = 0; dy < scale; ++dy) {
                for (int dx = 0; dx < scale; ++dx) {
                    image.setPixel((x + kQuietZone) * scale + dx, (y + kQuietZone) * scale + dy,
                                   qRgb(0, 0, 0));
                }
            }
        }
    }
    return image;
}

}  // namespace leme::gui::share
