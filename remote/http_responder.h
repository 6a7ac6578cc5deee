#pragma once
// The little HTTP the server speaks besides WebSocket, on the same port: GET / and the browser
// client's files (compiled in as the Qt resource :/leme-remote). The request head is peeked, not
// read, so a request for /ws is handed to the WebSocket server untouched.

#include <QByteArray>
#include <QString>
#include <QUrlQuery>

namespace leme::remote {

inline constexpr qsizetype kMaxRequestHead = 8192;

struct HttpRequest {
    QByteArray method;
    QString path;
    QUrlQuery query;
    bool websocketUpgrade = false;
};

enum class HttpParse { Incomplete, Bad, Complete };

// `head` is what has arrived so far; Complete once it holds the blank line ending the headers.
HttpParse parseHttpRequest(const QByteArray& head, HttpRequest& request);

QByteArray httpResponse(int status, const QByteArray& reason, const QByteArray& contentType,
                        const QByteArray& body);
// GET of a client file: "/" is index.html; anything not in the resource is 404.
QByteArray staticFileResponse(const HttpRequest& request);

}  // namespace leme::remote
