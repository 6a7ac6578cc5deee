#pragma once
// A QR code of a text (libqrencode), as an image a phone's camera reads off the screen.

#include <QImage>
#include <QString>

namespace leme::gui::share {

// Black modules on white with the standard four-module quiet zone, `scale` pixels a module.
// A null image if the text does not fit in a QR code.
QImage qrCodeImage(const QString& text, int scale = 4);

}  // namespace leme::gui::share
