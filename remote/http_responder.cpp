#include "remote/http_responder.h"

#include <QFile>
#include <QFileInfo>
#include <QList>
#include <QUrl>

namespace leme::remote {

HttpParse parseHttpRequest(const QByteArray& head, HttpRequest& request) {
    const qsizetype end = head.indexOf("\r\n\r\n");
    if (end < 0) return head.size() > kMaxRequestHead ? HttpParse::Bad : HttpParse::Incomplete;
    const QList<QByteArray> lines = head.left(end).split('\n');
    const QList<QByteArray> words = lines.front().trimmed().split(' ');
    if (words.size() != 3 || !words[2].startsWith("HTTP/1.")) return HttpParse::Bad;
    request = HttpRequest{};
    request.method = words[0];
    const QUrl url(QString::fromLatin1(words[1]));
    if (!url.isValid()) return HttpParse::Bad;
    request.path = url.path();
    request.query = QUrlQuery(url);
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QByteArray line = lines[i].trimmed();
        const qsizetype colon = line.indexOf(':');
        if (colon <= 0) continue;
        if (line.left(colon).trimmed().toLower() == "upgrade" &&
            line.mid(colon + 1).trimmed().toLower() == "websocket") {
            request.websocketUpgrade = true;
        }
    }
    return HttpParse::Complete;
}

QByteArray httpResponse(int status, const QByteArray& reason, const QByteArray& contentType,
                        const QByteArray& body) {
    QByteArray r = "HTTP/1.1 " + QByteArray::number(status) + ' ' + reason + "\r\n";
    r += "Content-Type: " + contentType + "\r\n";
    r += "Content-Length: " + QByteArray::number(body.size()) + "\r\n";
    // The page talks only to the server it came from.
    r += "Content-Security-Policy: default-src 'self'; connect-src 'self' ws: wss:\r\n";
    r += "X-Content-Type-Options: nosniff\r\nCache-Control: no-cache\r\nConnection: close\r\n\r\n";
    return r + body;
}

QByteArray staticFileResponse(const HttpRequest& request) {
    if (request.method != "GET") {
        return httpResponse(405, "Method Not Allowed", "text/plain", "GET only\n");
    }
    const QString name =
        request.path == QLatin1String("/") ? QStringLiteral("/index.html") : request.path;
    // Under the prefix only the client's files: no "..", which the resource system would resolve
    // into the program's other resources, and no directory (its listing, or an empty 200).
    const QString resource = QStringLiteral(":/leme-remote") + name;
    QFile file(resource);
    if (!name.startsWith(QLatin1Char('/')) || name.contains(QLatin1String("..")) ||
        !QFileInfo(resource).isFile() || !file.open(QIODevice::ReadOnly)) {
        return httpResponse(404, "Not Found", "text/plain", "not found\n");
    }
    QByteArray type = "application/octet-stream";
    if (name.endsWith(QLatin1String(".html"))) type = "text/html; charset=utf-8";
    if (name.endsWith(QLatin1String(".js"))) type = "text/javascript; charset=utf-8";
    if (name.endsWith(QLatin1String(".css"))) type = "text/css; charset=utf-8";
    return httpResponse(200, "OK", type, file.readAll());
}

}  // namespace leme::remote
