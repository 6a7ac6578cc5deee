#include "remote/steering_server.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSslCertificate>
#include <QSslKey>
#include <QSslServer>
#include <QTcpServer>
#include <QTcpSocket>
#include <QUrlQuery>
#include <QWebSocket>
#include <QWebSocketServer>
#include <algorithm>
#include <set>

#include "kernel/field.h"
#include "remote/access_token.h"
#include "remote/http_responder.h"
#include "remote/json_values.h"
#include "remote/protocol.h"

namespace leme::remote {

namespace {

constexpr int kTickMs = 10;
constexpr std::size_t kMaxLogPerTick = 200;
constexpr qsizetype kMaxNameLength = 32;
// RFC 6455's codes (Qt's enumeration holds no application range): 1008 policy violation for a
// missing or wrong token, 1011 (cannot fulfil) when the server is full.
constexpr auto kCloseUnauthorised = QWebSocketProtocol::CloseCodePolicyViolated;
constexpr auto kCloseFull = QWebSocketProtocol::CloseCodeBadOperation;

// Divided, not multiplied by 1e-9: 7.5 s reads 7.5, not 7.500000000000001.
double seconds(Nanoseconds t) { return static_cast<double>(t) / 1e9; }

}  // namespace

SteeringServer::SteeringServer(Simulator& simulator, ServerOptions options, QObject* parent)
    : QObject(parent),
      simulator_(simulator),
      options_(std::move(options)),
      relay_(std::make_shared<Relay>()) {
    relay_->target = this;
    timer_.setInterval(kTickMs);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &SteeringServer::tick);
}

SteeringServer::~SteeringServer() {
    {
        std::lock_guard lock(relay_->mutex);
        relay_->target = nullptr;
    }
    stop();
}

bool SteeringServer::start(QString& error) {
    if (options_.token.isEmpty()) {
        error = QStringLiteral("a server needs a token");
        return false;
    }
    if (!options_.certificateFile.isEmpty() || !options_.keyFile.isEmpty()) {
        QFile certificateFile(options_.certificateFile);
        QFile keyFile(options_.keyFile);
        if (!certificateFile.open(QIODevice::ReadOnly)) {
            error = QStringLiteral("--cert %1: cannot read").arg(options_.certificateFile);
            return false;
        }
        if (!keyFile.open(QIODevice::ReadOnly)) {
            error = QStringLiteral("--key %1: cannot read").arg(options_.keyFile);
            return false;
        }
        const QSslCertificate certificate(&certificateFile, QSsl::Pem);
        const QByteArray keyBytes = keyFile.readAll();
        QSslKey key(keyBytes, QSsl::Rsa, QSsl::Pem);
        if (key.isNull()) key = QSslKey(keyBytes, QSsl::Ec, QSsl::Pem);
        if (certificate.isNull()) {
            error =
                QStringLiteral("--cert %1: not a PEM certificate").arg(options_.certificateFile);
            return false;
        }
        if (key.isNull()) {
            error =
                QStringLiteral("--key %1: not a PEM RSA or EC private key").arg(options_.keyFile);
            return false;
        }
        auto* ssl = new QSslServer(this);
        QSslConfiguration configuration = QSslConfiguration::defaultConfiguration();
        configuration.setLocalCertificate(certificate);
        configuration.setPrivateKey(key);
        configuration.setPeerVerifyMode(QSslSocket::VerifyNone);
        ssl->setSslConfiguration(configuration);
        tcp_ = ssl;
        secure_ = true;
    } else {
        tcp_ = new QTcpServer(this);
    }
    websockets_ =
        new QWebSocketServer(QStringLiteral("leme"), QWebSocketServer::NonSecureMode, this);
    connect(websockets_, &QWebSocketServer::newConnection, this, &SteeringServer::acceptWebSocket);
    connect(tcp_, &QTcpServer::pendingConnectionAvailable, this, &SteeringServer::acceptTcp);
    if (!tcp_->listen(options_.listen.address, options_.listen.port)) {
        error = QStringLiteral("cannot listen on %1:%2: %3")
                    .arg(options_.listen.address.toString())
                    .arg(options_.listen.port)
                    .arg(tcp_->errorString());
        delete tcp_;
        tcp_ = nullptr;
        return false;
    }
    lastLogSequence_ = 0;
    timer_.start();
    return true;
}

void SteeringServer::stop() {
    timer_.stop();
    const bool hadClients = !sessions_.empty();
    for (auto& [socket, session] : sessions_) {
        if (session->socket) {
            session->socket->disconnect(this);
            session->socket->close(QWebSocketProtocol::CloseCodeGoingAway,
                                   QStringLiteral("the server stopped"));
            session->socket->deleteLater();
        }
    }
    sessions_.clear();
    if (tcp_) tcp_->close();
    if (hadClients) Q_EMIT clientsChanged();
}

bool SteeringServer::isListening() const { return tcp_ && tcp_->isListening(); }
QHostAddress SteeringServer::address() const {
    return tcp_ ? tcp_->serverAddress() : QHostAddress();
}
quint16 SteeringServer::port() const { return tcp_ ? tcp_->serverPort() : 0; }

QUrl SteeringServer::pageUrl() const {
    QUrl url;
    url.setScheme(secure_ ? QStringLiteral("https") : QStringLiteral("http"));
    url.setHost(address().toString());
    url.setPort(port());
    url.setPath(QStringLiteral("/"));
    url.setQuery(QStringLiteral("token=") + options_.token);
    return url;
}

QUrl SteeringServer::viewerPageUrl() const {
    if (options_.viewerToken.isEmpty()) return {};
    QUrl url = pageUrl();
    url.setQuery(QStringLiteral("token=") + options_.viewerToken);
    return url;
}

Access SteeringServer::accessFor(const QString& token) const {
    if (tokensEqual(token, options_.token)) return Access::Steer;
    if (!options_.viewerToken.isEmpty() && tokensEqual(token, options_.viewerToken)) {
        return Access::Watch;
    }
    return Access::None;
}

QList<ClientStatus> SteeringServer::clients() const {
    QList<ClientStatus> list;
    for (const auto& [socket, session] : sessions_) {
        if (session->authenticated) list << session->status;
    }
    std::sort(list.begin(), list.end(),
              [](const ClientStatus& a, const ClientStatus& b) { return a.name < b.name; });
    return list;
}

// --- Connections ---

void SteeringServer::acceptTcp() {
    while (QTcpSocket* socket = tcp_->nextPendingConnection()) {
        // No Nagle: a frame or an answer is a small write that must not wait for the client's
        // delayed ACK (40 ms on Linux, measured by bench_remote).
        socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        // Nobody is authenticated yet: hold no more than a request head for them.
        socket->setReadBufferSize(kMaxRequestHead + 4);
        connect(socket, &QTcpSocket::readyRead, this, [this, socket] { readRequestHead(socket); });
        // A connection that never finishes its request head is not kept open.
        QTimer::singleShot(options_.helloTimeoutMs, socket, [socket] {
            if (socket->property("leme.handedOver").toBool()) return;
            socket->abort();
            socket->deleteLater();
        });
        if (socket->bytesAvailable() > 0) readRequestHead(socket);
    }
}

namespace {

// Answers a plain HTTP request and lets the socket go once the answer is out.
void finishHttp(QTcpSocket* socket, const QByteArray& response) {
    socket->setProperty("leme.handedOver", true);  // the head timeout has nothing left to do
    QObject::connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
    socket->write(response);
    socket->disconnectFromHost();
}

}  // namespace

void SteeringServer::readRequestHead(QTcpSocket* socket) {
    if (socket->property("leme.handedOver").toBool()) return;
    HttpRequest request;
    // Peeked: a WebSocket upgrade must reach QWebSocketServer whole.
    const HttpParse parse = parseHttpRequest(socket->peek(kMaxRequestHead + 4), request);
    if (parse == HttpParse::Incomplete) return;
    if (parse == HttpParse::Bad) {
        finishHttp(socket, httpResponse(400, "Bad Request", "text/plain", "bad request\n"));
        return;
    }
    if (request.path == QLatin1String("/ws")) {
        if (!request.websocketUpgrade) {
            finishHttp(socket, httpResponse(426, "Upgrade Required", "text/plain",
                                            "/ws is the WebSocket (docs/remote.md)\n"));
            return;
        }
        // A wrong token in the query is refused before the handshake.
        if (request.query.hasQueryItem(QStringLiteral("token")) &&
            accessFor(request.query.queryItemValue(QStringLiteral("token"))) == Access::None) {
            ++refusedConnections_;
            finishHttp(socket, httpResponse(401, "Unauthorized", "text/plain", "wrong token\n"));
            return;
        }
        socket->setProperty("leme.handedOver", true);
        socket->disconnect(this);
        socket->setReadBufferSize(0);  // the WebSocket limits its messages itself
        websockets_->handleConnection(socket);
        return;
    }
    socket->disconnect(this);
    socket->read(socket->bytesAvailable());
    finishHttp(socket, staticFileResponse(request));
}

void SteeringServer::acceptWebSocket() {
    while (QWebSocket* socket = websockets_->nextPendingConnection()) {
        socket->setParent(this);
        socket->setMaxAllowedIncomingMessageSize(static_cast<quint64>(options_.maxMessageBytes));
        socket->setMaxAllowedIncomingFrameSize(static_cast<quint64>(options_.maxMessageBytes));
        if (static_cast<int>(sessions_.size()) >= options_.maxClients) {
            ++refusedConnections_;
            socket->close(kCloseFull, QStringLiteral("too many clients"));
            socket->deleteLater();
            continue;
        }
        auto session = std::make_unique<ClientSession>(socket, options_.messagesPerSecond,
                                                       options_.messageBurst);
        session->status.peer =
            QStringLiteral("%1:%2").arg(socket->peerAddress().toString()).arg(socket->peerPort());
        // Checked before the handshake: a token here is a right one.
        session->queryAccess =
            accessFor(QUrlQuery(socket->requestUrl()).queryItemValue(QStringLiteral("token")));
        ClientSession* raw = session.get();
        sessions_.emplace(socket, std::move(session));
        connect(socket, &QWebSocket::textMessageReceived, this,
                [this, raw](const QString& text) { receive(*raw, text.toUtf8()); });
        connect(socket, &QWebSocket::binaryMessageReceived, this,
                [this, raw](const QByteArray& data) { receive(*raw, data); });
        // Queued: a socket may report its end while the server is going through the sessions.
        connect(
            socket, &QWebSocket::disconnected, this, [this, socket] { dropClient(socket); },
            Qt::QueuedConnection);
        QTimer::singleShot(options_.helloTimeoutMs, socket, [this, socket] {
            auto it = sessions_.find(socket);
            if (it != sessions_.end() && !it->second->authenticated) {
                refuse(socket, QStringLiteral("no hello"));
            }
        });
    }
}

void SteeringServer::refuse(QWebSocket* socket, const QString& reason) {
    ++refusedConnections_;
    socket->close(kCloseUnauthorised, reason);
    dropClient(socket);
}

void SteeringServer::dropClient(QWebSocket* socket) {
    auto it = sessions_.find(socket);
    if (it == sessions_.end()) return;
    const bool wasShown = it->second->authenticated;
    sessions_.erase(it);
    socket->disconnect(this);
    socket->deleteLater();
    if (wasShown) Q_EMIT clientsChanged();
}

QString SteeringServer::uniqueName(const QString& wanted) const {
    static const QRegularExpression unsafe(QStringLiteral("[^A-Za-z0-9_.@-]"));
    QString base = wanted;
    base.replace(unsafe, QStringLiteral("-"));
    base.truncate(kMaxNameLength);
    if (base.isEmpty()) base = QStringLiteral("client");
    auto taken = [this](const QString& name) {
        return std::any_of(sessions_.begin(), sessions_.end(), [&](const auto& entry) {
            return entry.second->authenticated && entry.second->status.name == name;
        });
    };
    QString name = base;
    for (int n = 2; taken(name); ++n) name = base + QLatin1Char('-') + QString::number(n);
    return name;
}

// --- Messages ---

void SteeringServer::send(ClientSession& session, const QJsonObject& message) {
    if (!session.socket || session.socket->state() != QAbstractSocket::ConnectedState) return;
    if (session.socket->bytesToWrite() > options_.maxBacklogBytes) {
        // Aborted, not dropped here: a caller may be going through sessions_. The queued
        // disconnected signal drops it.
        session.socket->abort();
        return;
    }
    session.socket->sendTextMessage(QString::fromUtf8(encode(message)));
}

void SteeringServer::receive(ClientSession& session, const QByteArray& text) {
    if (!session.socket) return;
    ClientMessage message;
    QString error;
    const bool parsed = parseClientMessage(text, message, error);
    if (!session.authenticated) {
        // Until the token is shown, anything but a good hello closes the connection.
        if (!parsed || message.type != ClientMessageType::Hello) {
            refuse(session.socket, parsed ? QStringLiteral("the first message must be hello")
                                          : QStringLiteral("hello: ") + error);
            return;
        }
        handleHello(session, message);
        return;
    }
    if (!session.limiter.take()) {
        ++session.status.rateLimited;
        // One error a second at most: the answer to a flood must not be a flood.
        const auto now = std::chrono::steady_clock::now();
        if (now - session.lastLimitError > std::chrono::seconds(1)) {
            session.lastLimitError = now;
            send(session, errorMessage(QStringLiteral("rate limit: %1 messages a second")
                                           .arg(options_.messagesPerSecond),
                                       session.status.malformed, message.id));
        }
        return;
    }
    if (!parsed) {
        countMalformed(session, error, message.id);
        return;
    }
    handleMessage(session, message);
}

void SteeringServer::countMalformed(ClientSession& session, const QString& error,
                                    const QJsonValue& id) {
    ++session.status.malformed;
    ++malformedTotal_;
    send(session, errorMessage(error, session.status.malformed, id));
}

void SteeringServer::handleHello(ClientSession& session, const ClientMessage& message) {
    const Access access =
        session.queryAccess != Access::None ? session.queryAccess : accessFor(message.token);
    if (access == Access::None) {
        refuse(session.socket, message.token.isEmpty() ? QStringLiteral("no token")
                                                       : QStringLiteral("wrong token"));
        return;
    }
    session.authenticated = true;
    session.status.name = uniqueName(
        message.name.isEmpty() ? QStringLiteral("client-%1").arg(++anonymousCount_) : message.name);
    session.status.readOnly = options_.readOnly || message.readOnly || access == Access::Watch;
    send(session, QJsonObject{{QStringLiteral("type"), QStringLiteral("welcome")},
                              {QStringLiteral("protocol"), kProtocolVersion},
                              {QStringLiteral("name"), session.status.name},
                              {QStringLiteral("readOnly"), session.status.readOnly},
                              {QStringLiteral("fieldCount"),
                               static_cast<qint64>(simulator_.fields().size())}});
    Q_EMIT clientsChanged();
}

void SteeringServer::handleMessage(ClientSession& session, const ClientMessage& message) {
    switch (message.type) {
        case ClientMessageType::Hello:
            countMalformed(session, QStringLiteral("hello: already said"), message.id);
            return;
        case ClientMessageType::List: {
            // Metadata is fixed once loaded, so it is read here, not on the simulation thread.
            QJsonArray fields;
            for (const Field* f : simulator_.fields()) fields.append(fieldMetadataJson(*f));
            send(session, QJsonObject{{QStringLiteral("type"), QStringLiteral("fields")},
                                      {QStringLiteral("id"), message.id},
                                      {QStringLiteral("fields"), fields}});
            return;
        }
        case ClientMessageType::Subscribe:
            subscribe(session, message);
            return;
        case ClientMessageType::Steer:
            steer(session, message);
            return;
        case ClientMessageType::Control:
            control(session, message);
            return;
        case ClientMessageType::Ping:
            send(session, QJsonObject{{QStringLiteral("type"), QStringLiteral("pong")},
                                      {QStringLiteral("id"), message.id}});
            return;
    }
}

void SteeringServer::subscribe(ClientSession& session, const ClientMessage& message) {
    std::vector<int> indices;
    std::set<int> seen;
    const auto& all = simulator_.fields();
    for (const QString& glob : message.fields) {
        const std::vector<Field*> matched = simulator_.fieldsMatching(glob.toStdString());
        if (matched.empty()) {
            countMalformed(
                session,
                QStringLiteral("subscribe: no field matches \"%1\"%2")
                    .arg(glob, QString::fromStdString(simulator_.suggestField(glob.toStdString()))),
                message.id);
            return;
        }
        for (Field* f : matched) {
            const auto at = std::find(all.begin(), all.end(), f) - all.begin();
            if (seen.insert(static_cast<int>(at)).second) indices.push_back(static_cast<int>(at));
        }
    }
    session.fields = std::move(indices);
    session.framePeriod = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / message.rate));
    session.nextFrame = std::chrono::steady_clock::now();
    send(session, answerMessage(message.id, true));
}

void SteeringServer::steer(ClientSession& session, const ClientMessage& message) {
    ++session.status.commands;
    if (session.status.readOnly) {
        send(session, answerMessage(message.id, false,
                                    QStringLiteral("%1 is read-only: it may watch, not steer")
                                        .arg(session.status.name)));
        return;
    }
    SteeringCommand command = message.command;
    command.origin = "remote:" + session.status.name.toStdString();
    QPointer<QWebSocket> socket = session.socket;
    const QJsonValue id = message.id;
    onSimulation([command](Simulator& sim) { return sim.execute(command); },
                 [this, socket, id](const Result& result) {
                     auto it = sessions_.find(socket.data());
                     if (!socket || it == sessions_.end()) return;  // gone: nobody to tell
                     send(*it->second,
                          answerMessage(id, result.ok, QString::fromStdString(result.message)));
                 });
}

void SteeringServer::control(ClientSession& session, const ClientMessage& message) {
    ++session.status.commands;
    if (session.status.readOnly) {
        send(session, answerMessage(message.id, false,
                                    QStringLiteral("%1 is read-only: it may watch, not run or "
                                                   "hold")
                                        .arg(session.status.name)));
        return;
    }
    simulator_.post(ControlCommand{message.control, std::nullopt});
    send(session, answerMessage(message.id, true));
}

// --- The simulation thread ---

void SteeringServer::onSimulation(std::function<Result(Simulator&)> task,
                                  std::function<void(Result)> done) {
    (void)simulator_.post(
        [relay = relay_, task = std::move(task), done = std::move(done)](Simulator& sim) {
            Result result = task(sim);
            std::lock_guard lock(relay->mutex);
            if (relay->target) {
                QMetaObject::invokeMethod(
                    relay->target, [done, result] { done(result); }, Qt::QueuedConnection);
            }
            return result;
        });
}

void SteeringServer::tick() {
    sendLog();
    requestFrame();
}

void SteeringServer::requestFrame() {
    if (captureInFlight_) return;
    const auto now = std::chrono::steady_clock::now();
    std::set<int> wanted;
    for (const auto& [socket, session] : sessions_) {
        if (session->authenticated && !session->fields.empty() && now >= session->nextFrame) {
            wanted.insert(session->fields.begin(), session->fields.end());
        }
    }
    if (wanted.empty()) return;
    captureInFlight_ = true;
    auto frame = std::make_shared<RemoteFrame>();
    frame->serial = nextSerial_++;
    const std::vector<int> indices(wanted.begin(), wanted.end());
    onSimulation(
        [frame, indices](Simulator& sim) {
            captureFrame(sim, indices, *frame);
            return Result::success();
        },
        [this, frame](const Result&) { deliverFrame(frame); });
}

void SteeringServer::deliverFrame(std::shared_ptr<RemoteFrame> frame) {
    captureInFlight_ = false;
    const auto now = std::chrono::steady_clock::now();
    const auto& fields = simulator_.fields();
    for (auto& [socket, session] : sessions_) {
        if (!session->authenticated || session->fields.empty() || now < session->nextFrame ||
            !session->socket) {
            continue;
        }
        // Every subscribed field must be in it (a subscription may have grown since).
        if (std::any_of(session->fields.begin(), session->fields.end(),
                        [&](int i) { return !frame->values.contains(i); })) {
            continue;
        }
        session->nextFrame = std::max(session->nextFrame + session->framePeriod, now);
        if (session->socket->bytesToWrite() > options_.maxPendingBytes) {
            ++session->status.framesDropped;  // latest-wins: it gets a newer one later
            continue;
        }
        QJsonObject values;
        QJsonArray forced;
        for (int i : session->fields) {
            const QString path =
                QString::fromStdString(fields[static_cast<std::size_t>(i)]->path());
            values.insert(path, frame->values.value(i));
            if (frame->forced.contains(i)) forced.append(path);
        }
        send(*session,
             QJsonObject{
                 {QStringLiteral("type"), QStringLiteral("frame")},
                 {QStringLiteral("serial"), static_cast<qint64>(frame->serial)},
                 {QStringLiteral("time"), seconds(frame->simulationTime)},
                 {QStringLiteral("state"), QString::fromLatin1(simulatorStateName(frame->state))},
                 {QStringLiteral("instants"), static_cast<qint64>(frame->instants)},
                 {QStringLiteral("values"), values},
                 {QStringLiteral("forced"), forced}});
        ++session->status.framesSent;
    }
}

void SteeringServer::sendLog() {
    std::vector<LogEntry> entries = simulator_.logger().entriesAfter(lastLogSequence_);
    if (entries.empty()) return;
    lastLogSequence_ = entries.back().sequence;
    if (entries.size() > kMaxLogPerTick) {
        entries.erase(entries.begin(), entries.end() - static_cast<std::ptrdiff_t>(kMaxLogPerTick));
    }
    QJsonArray list;
    for (const LogEntry& e : entries) {
        list.append(
            QJsonObject{{QStringLiteral("time"), seconds(e.simulationTime)},
                        {QStringLiteral("level"), QString::fromLatin1(logLevelName(e.level))},
                        {QStringLiteral("source"), QString::fromStdString(e.source)},
                        {QStringLiteral("message"), QString::fromStdString(e.message)}});
    }
    const QJsonObject message{{QStringLiteral("type"), QStringLiteral("log")},
                              {QStringLiteral("entries"), list}};
    for (auto& [socket, session] : sessions_) {
        if (session->authenticated) send(*session, message);
    }
}

}  // namespace leme::remote
