#pragma once
// A WebSocket client for the remote tests: it keeps every message the server sent, so a test
// waits for the one it expects.

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QList>
#include <QTest>
#include <QUrl>
#include <QWebSocket>
#include <functional>
#include <optional>

namespace leme::remote::testing {

class TestClient {
  public:
    TestClient() {
        QObject::connect(&socket, &QWebSocket::textMessageReceived, [this](const QString& text) {
            messages << QJsonDocument::fromJson(text.toUtf8()).object();
        });
        QObject::connect(&socket, &QWebSocket::disconnected, [this] {
            closed = true;
            closeCode = socket.closeCode();
        });
    }

    // Opens ws://127.0.0.1:PORT/ws (with ?token= when given); true once connected.
    bool open(quint16 port, const QString& token = {}, const QString& scheme = "ws") {
        QUrl url(QStringLiteral("%1://127.0.0.1:%2/ws").arg(scheme).arg(port));
        if (!token.isNull()) url.setQuery(QStringLiteral("token=") + token);
        // The tests' certificates are self-signed.
        QObject::connect(&socket, &QWebSocket::sslErrors, [this] { socket.ignoreSslErrors(); });
        socket.open(url);
        return waitUntil([this] {
                   return socket.state() == QAbstractSocket::ConnectedState || closed ||
                          socket.state() == QAbstractSocket::UnconnectedState;
               }) &&
               socket.state() == QAbstractSocket::ConnectedState;
    }
    void sendJson(const QJsonObject& message) {
        socket.sendTextMessage(QString::fromUtf8(QJsonDocument(message).toJson()));
    }
    bool hello(const QString& name, const QString& token = {}, bool readOnly = false) {
        QJsonObject m{{"type", "hello"}, {"protocol", 1}, {"name", name}, {"readOnly", readOnly}};
        if (!token.isEmpty()) m.insert("token", token);
        sendJson(m);
        return waitFor("welcome").has_value();
    }
    // The first message of `type` not yet taken that satisfies `accept`, within `ms`.
    std::optional<QJsonObject> waitFor(const QString& type,
                                       std::function<bool(const QJsonObject&)> accept = {},
                                       int ms = 5000) {
        std::optional<QJsonObject> found;
        waitUntil(
            [&] {
                for (qsizetype i = 0; i < messages.size(); ++i) {
                    const QJsonObject& m = messages[i];
                    if (m.value("type").toString() == type && (!accept || accept(m))) {
                        found = m;
                        messages.remove(0, i + 1);
                        return true;
                    }
                }
                return false;
            },
            ms);
        return found;
    }
    std::optional<QJsonObject> answer(int id, int ms = 5000) {
        return waitFor(
            "answer", [id](const QJsonObject& m) { return m.value("id").toInt() == id; }, ms);
    }
    // True once the answer to `id` has come with "ok" equal to `ok`; false on a timeout, so a
    // refusal the server never sent does not pass for one.
    bool answered(int id, bool ok, int ms = 5000) {
        const auto a = answer(id, ms);
        return a && a->value("ok").isBool() && a->value("ok").toBool() == ok;
    }
    bool waitClosed(int ms = 5000) {
        return waitUntil([this] { return closed; }, ms);
    }

    static bool waitUntil(const std::function<bool()>& done, int ms = 5000) {
        QElapsedTimer timer;
        timer.start();
        while (!done()) {
            if (timer.elapsed() > ms) return false;
            QTest::qWait(5);
        }
        return true;
    }

    QWebSocket socket;
    QList<QJsonObject> messages;
    bool closed = false;
    QWebSocketProtocol::CloseCode closeCode = QWebSocketProtocol::CloseCodeNormal;
};

}  // namespace leme::remote::testing
