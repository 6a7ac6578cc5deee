#pragma once
// The remote steering server (issue 19, docs/remote.md). One port: HTTP for the browser client
// and WebSocket at /ws. It steers a Simulator whose loop runs on another thread (Simulator::serve,
// as in leme-cli serve or the workbench): every command goes through Simulator::execute between
// instants, so it is journaled and replays bit for bit like one from the GUI; frames are taken on
// the simulation thread for the fields some client subscribed to, and each client gets the
// newest at its own rate. A slow client misses frames; the simulation never waits for it.

#include <QHostAddress>
#include <QList>
#include <QObject>
#include <QTimer>
#include <QUrl>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "kernel/simulator.h"
#include "remote/client_session.h"
#include "remote/frame_capture.h"
#include "remote/listen_address.h"

class QTcpServer;
class QTcpSocket;
class QWebSocketServer;
class QWebSocket;

namespace leme::remote {

struct ClientMessage;

struct ServerOptions {
    ListenAddress listen;
    QString token;            // required of every connection
    QString viewerToken;      // optional: a second token that lets a client watch, never steer
    bool readOnly = false;    // every client watches only
    QString certificateFile;  // TLS when both are given
    QString keyFile;
    qint64 maxMessageBytes = 64 * 1024;
    double messagesPerSecond = 200.0;  // per client, on average
    double messageBurst = 400.0;
    qint64 maxPendingBytes = 512 * 1024;  // a client with more unsent skips frames
    // A client with more unsent than this is disconnected: answers and the log are not
    // latest-wins like frames, so a client that never reads would otherwise grow them forever.
    qint64 maxBacklogBytes = 8 * 1024 * 1024;
    int maxClients = 32;
    int helloTimeoutMs = 5000;
};

class SteeringServer : public QObject {
    Q_OBJECT
  public:
    // `simulator` must outlive the server; its loop runs (or will run) on another thread.
    SteeringServer(Simulator& simulator, ServerOptions options, QObject* parent = nullptr);
    ~SteeringServer() override;

    // Listens; false with the reason (address in use, a certificate that does not load...).
    bool start(QString& error);
    void stop();
    bool isListening() const;
    QHostAddress address() const;
    quint16 port() const;
    bool isSecure() const { return secure_; }
    const QString& token() const { return options_.token; }
    // The page with the token in its query: what to open, or to put in a QR code.
    QUrl pageUrl() const;
    // The same with the viewer token (empty without one).
    QUrl viewerPageUrl() const;

    QList<ClientStatus> clients() const;
    std::uint64_t malformedTotal() const { return malformedTotal_; }
    std::uint64_t refusedConnections() const { return refusedConnections_; }

  Q_SIGNALS:
    void clientsChanged();

  private:
    // Hands results from the simulation thread to this object's thread while it lives.
    struct Relay {
        std::mutex mutex;
        SteeringServer* target = nullptr;
    };

    Access accessFor(const QString& token) const;
    void acceptTcp();
    void readRequestHead(QTcpSocket* socket);
    void acceptWebSocket();
    void receive(ClientSession& session, const QByteArray& text);
    void handleHello(ClientSession& session, const ClientMessage& message);
    void handleMessage(ClientSession& session, const ClientMessage& message);
    void subscribe(ClientSession& session, const ClientMessage& message);
    void steer(ClientSession& session, const ClientMessage& message);
    void control(ClientSession& session, const ClientMessage& message);
    void countMalformed(ClientSession& session, const QString& error, const QJsonValue& id = {});
    void refuse(QWebSocket* socket, const QString& reason);
    void dropClient(QWebSocket* socket);
    void send(ClientSession& session, const QJsonObject& message);
    QString uniqueName(const QString& wanted) const;

    // Runs `task` on the simulation thread; `done` gets its result on this thread.
    void onSimulation(std::function<Result(Simulator&)> task, std::function<void(Result)> done);
    void tick();
    void requestFrame();
    void deliverFrame(std::shared_ptr<RemoteFrame> frame);
    void sendLog();

    Simulator& simulator_;
    ServerOptions options_;
    bool secure_ = false;
    QTcpServer* tcp_ = nullptr;
    QWebSocketServer* websockets_ = nullptr;
    std::map<QWebSocket*, std::unique_ptr<ClientSession>> sessions_;
    std::shared_ptr<Relay> relay_;
    QTimer timer_;
    bool captureInFlight_ = false;
    std::uint64_t nextSerial_ = 1;
    std::uint64_t lastLogSequence_ = 0;
    std::uint64_t malformedTotal_ = 0;
    std::uint64_t refusedConnections_ = 0;
    int anonymousCount_ = 0;
};

}  // namespace leme::remote
