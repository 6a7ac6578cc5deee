#include "remote/listen_address.h"

namespace leme::remote {

bool parseListenAddress(const QString& text, ListenAddress& out, QString& error) {
    out = ListenAddress{};
    QString host;
    QString portText = text;
    if (text.startsWith(QLatin1Char('['))) {  // [::1]:8080
        const qsizetype close = text.indexOf(QLatin1String("]:"));
        if (close < 0) {
            error = QStringLiteral("--listen %1: expected [IPV6]:PORT").arg(text);
            return false;
        }
        host = text.mid(1, close - 1);
        portText = text.mid(close + 2);
    } else if (const qsizetype colon = text.lastIndexOf(QLatin1Char(':')); colon >= 0) {
        host = text.left(colon);
        portText = text.mid(colon + 1);
    }
    bool ok = false;
    const uint port = portText.toUInt(&ok);
    if (!ok || port > 65535) {
        error =
            QStringLiteral("--listen %1: expected ADDRESS:PORT with a port 0..65535, got \"%2\"")
                .arg(text, portText);
        return false;
    }
    out.port = static_cast<quint16>(port);
    if (!host.isEmpty()) {
        QHostAddress address;
        if (host == QLatin1String("localhost")) {
            address = QHostAddress(QHostAddress::LocalHost);
        } else if (!address.setAddress(host)) {
            error = QStringLiteral("--listen %1: \"%2\" is not an IP address").arg(text, host);
            return false;
        }
        out.address = address;
        out.explicitAddress = true;
    }
    return true;
}

bool isLoopback(const QHostAddress& address) { return address.isLoopback(); }

}  // namespace leme::remote
