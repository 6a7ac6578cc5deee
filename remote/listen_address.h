#pragma once
// Where the server listens. Loopback unless an address is named: "--listen 8080" or ":8080" is
// 127.0.0.1:8080, and only "--listen 0.0.0.0:8080" (or a host's own address) opens it to the
// network, so exposing a simulation is always a choice written on the command line.

#include <QHostAddress>
#include <QString>

namespace leme::remote {

struct ListenAddress {
    QHostAddress address = QHostAddress(QHostAddress::LocalHost);
    quint16 port = 0;  // 0: any free port
    bool explicitAddress = false;
};

// "127.0.0.1:8080", "[::1]:8080", "0.0.0.0:8080", ":8080", "8080". False with a message naming
// the text when it is none of these.
bool parseListenAddress(const QString& text, ListenAddress& out, QString& error);

// True for 127.0.0.0/8 and ::1.
bool isLoopback(const QHostAddress& address);

}  // namespace leme::remote
