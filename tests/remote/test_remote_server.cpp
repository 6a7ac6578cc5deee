// The remote steering server (issue 19) on the baseline, in process: a HeadlessSimulation on its
// thread and the SteeringServer on this one, driven by real WebSocket clients over loopback.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QJsonArray>
#include <QNetworkInterface>
#include <QProcess>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <limits>
#include <sstream>

#include "kernel/field.h"
#include "kernel/journal.h"
#include "remote/access_token.h"
#include "remote/headless_simulation.h"
#include "remote/listen_address.h"
#include "remote/steering_server.h"
#include "tests/remote/remote_test_client.h"

using namespace leme;
using namespace leme::remote;
using leme::remote::testing::TestClient;

namespace {

const QString kToken = QStringLiteral("0123456789abcdef0123456789abcdef");
const char* kSolarConstant = "SunIrradiance.SunIrr_P_SolarConstant";

// The baseline with a server on a free loopback port.
struct Fixture {
    explicit Fixture(ServerOptions options = {}, std::optional<Speed> speed = std::nullopt,
                     std::optional<Nanoseconds> holdAt = std::nullopt) {
        const auto errors = simulation.load(LEME_SOURCE_DIR "/scenarios/baseline");
        if (!errors.empty()) qFatal("%s", errors.front().c_str());
        if (speed) simulation.simulator().timeKeeper().setSpeed(*speed);
        if (holdAt) simulation.holdAt(*holdAt);
        options.token = kToken;
        server = std::make_unique<SteeringServer>(simulation.simulator(), options);
        QString error;
        if (!server->start(error)) qFatal("%s", qPrintable(error));
        simulation.start();
    }
    // A field's text read on the simulation thread.
    std::string valueText(const std::string& path) {
        std::string text;
        auto done = simulation.simulator().post([&](Simulator& sim) {
            text = sim.findField(path)->valueText();
            return Result::success();
        });
        done.wait();
        return text;
    }
    Nanoseconds time() {
        Nanoseconds t = 0;
        simulation.simulator()
            .post([&](Simulator& sim) {
                t = sim.simulationTime();
                return Result::success();
            })
            .wait();
        return t;
    }
    quint16 port() const { return server->port(); }

    HeadlessSimulation simulation;
    std::unique_ptr<SteeringServer> server;
};

QJsonObject steer(int id, const QString& action, const QString& path, const QJsonValue& value) {
    QJsonObject m{{"type", "steer"}, {"id", id}, {"action", action}, {"path", path}};
    if (!value.isUndefined()) m.insert("value", value);
    return m;
}

}  // namespace

class TestRemoteServer : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void twoClientsOneReadOnly();
    void kernelRefusalIsTheAnswer();
    void wrongOrMissingTokenIsClosed();
    void listenNeedsAnExplicitAddressToLeaveLoopback();
    void malformedFloodIsCountedAndTheRunGoesOn();
    void wrongTypesAreAnsweredOneByOne();
    void oversizedMessageClosesOnlyThatClient();
    void aClientThatNeverReadsIsDisconnected();
    void vanishingMidDragLeavesTheLastValue();
    void remoteJournalReplaysToTheSameBits();
    void servesTheBrowserClient();
    void tokenFileIsOwnerOnly();
    void tlsWhenACertificateIsGiven();
};

// Both watch the same field; the steering client's set reaches both frames, the read-only
// client's set is refused and changes nothing (reference: the value set, and the baseline's
// own 1361 W/m^2 before it).
void TestRemoteServer::twoClientsOneReadOnly() {
    Fixture f;
    TestClient pilot, watcher;
    QVERIFY(pilot.open(f.port(), kToken));
    QVERIFY(watcher.open(f.port(), kToken));
    QVERIFY(pilot.hello("pilot"));
    QVERIFY(watcher.hello("watcher", {}, true));
    QCOMPARE(f.server->clients().size(), 2);
    QVERIFY(f.server->clients()[1].readOnly);  // sorted by name: pilot, watcher
    for (TestClient* c : {&pilot, &watcher}) {
        c->sendJson({{"type", "subscribe"},
                     {"id", 1},
                     {"fields", QJsonArray{kSolarConstant}},
                     {"rate", 50}});
        QVERIFY(c->answer(1));
        const auto frame = c->waitFor("frame");
        QVERIFY(frame);
        QCOMPARE(frame->value("values").toObject().value(kSolarConstant).toDouble(), 1361.0);
    }
    watcher.sendJson(steer(2, "set", kSolarConstant, 1000.0));
    const auto refused = watcher.answer(2);
    QVERIFY(refused);
    QVERIFY(!refused->value("ok").toBool());
    QVERIFY(refused->value("error").toString().contains("read-only"));
    watcher.sendJson({{"type", "control"}, {"id", 3}, {"action", "run"}});
    QVERIFY(watcher.answered(3, false));
    // The journal's words and a step are steering too.
    watcher.sendJson(
        {{"type", "steer"}, {"id", 5}, {"command", "force " + QString(kSolarConstant) + " 1000"}});
    QVERIFY(watcher.answered(5, false));
    watcher.sendJson({{"type", "control"}, {"id", 6}, {"action", "step"}});
    QVERIFY(watcher.answered(6, false));
    QCOMPARE(f.valueText(kSolarConstant), std::string("1361"));

    pilot.sendJson(steer(4, "set", kSolarConstant, 1300.5));
    const auto applied = pilot.answer(4);
    QVERIFY(applied);
    QVERIFY2(applied->value("ok").toBool(), qPrintable(applied->value("error").toString()));
    for (TestClient* c : {&pilot, &watcher}) {
        QVERIFY(c->waitFor("frame", [](const QJsonObject& m) {
            return m.value("values").toObject().value(kSolarConstant).toDouble() == 1300.5;
        }));
    }
    QCOMPARE(f.valueText(kSolarConstant), std::string("1300.5"));

    // A viewer token lets a client watch and never steer, in the query or in the hello; the
    // steering token still steers.
    {
        ServerOptions options;
        options.viewerToken = QStringLiteral("viewer-token-viewer-token");
        Fixture shared(options);
        TestClient audience, inHello, presenter;
        QVERIFY(audience.open(shared.port(), options.viewerToken));
        QVERIFY(audience.hello("audience"));
        QVERIFY(inHello.open(shared.port()));
        QVERIFY(inHello.hello("late", options.viewerToken));
        QVERIFY(presenter.open(shared.port(), kToken));
        QVERIFY(presenter.hello("presenter"));
        for (TestClient* c : {&audience, &inHello}) {
            c->sendJson(steer(1, "set", kSolarConstant, 1000.0));
            QVERIFY(c->answered(1, false));
        }
        presenter.sendJson(steer(1, "set", kSolarConstant, 1001.0));
        QVERIFY(presenter.answered(1, true));
        QCOMPARE(shared.valueText(kSolarConstant), std::string("1001"));
        QVERIFY(
            shared.server->viewerPageUrl().toString().endsWith("?token=" + options.viewerToken));
    }

    // --read-only: every client watches, whatever its hello says.
    ServerOptions options;
    options.readOnly = true;
    Fixture watchOnly(options);
    TestClient c;
    QVERIFY(c.open(watchOnly.port(), kToken));
    QVERIFY(c.hello("pilot"));
    c.sendJson(steer(1, "set", kSolarConstant, 1000.0));
    QVERIFY(c.answered(1, false));
    QCOMPARE(watchOnly.valueText(kSolarConstant), std::string("1361"));
}

// A command the kernel refuses is answered with the kernel's own reason (reference:
// Simulator::check of the same command).
void TestRemoteServer::kernelRefusalIsTheAnswer() {
    Fixture f;
    TestClient c;
    QVERIFY(c.open(f.port(), kToken));
    QVERIFY(c.hello("pilot"));
    SteeringCommand command;
    command.action = SteeringAction::Set;
    command.target = "Controller.Ctrl_P_Mode";
    command.value = *parseLiteral("NoSuchMode");
    std::string expected;
    f.simulation.simulator()
        .post([&](Simulator& sim) {
            expected = sim.check(command).message;
            return Result::success();
        })
        .wait();
    QVERIFY(!expected.empty());
    c.sendJson(
        {{"type", "steer"}, {"id", 7}, {"command", "set Controller.Ctrl_P_Mode NoSuchMode"}});
    const auto answer = c.answer(7);
    QVERIFY(answer);
    QVERIFY(!answer->value("ok").toBool());
    QCOMPARE(answer->value("error").toString().toStdString(), expected);
}

void TestRemoteServer::wrongOrMissingTokenIsClosed() {
    Fixture f;
    {  // a wrong token in the query: refused before the handshake
        TestClient c;
        QVERIFY(!c.open(f.port(), QStringLiteral("wrong-token-wrong-token")));
    }
    {  // no token anywhere: the hello is refused and the connection closed
        TestClient c;
        QVERIFY(c.open(f.port()));
        c.sendJson({{"type", "hello"}, {"protocol", 1}, {"name", "intruder"}});
        QVERIFY(c.waitClosed());
        QCOMPARE(c.closeCode, QWebSocketProtocol::CloseCodePolicyViolated);
        QVERIFY(!c.waitFor("welcome", {}, 100));
    }
    {  // a wrong token in the hello
        TestClient c;
        QVERIFY(c.open(f.port()));
        c.sendJson({{"type", "hello"}, {"protocol", 1}, {"token", "not-the-token-at-all"}});
        QVERIFY(c.waitClosed());
    }
    {  // anything before the hello
        TestClient c;
        QVERIFY(c.open(f.port()));
        c.sendJson(
            {{"type", "steer"}, {"id", 1}, {"command", "set " + QString(kSolarConstant) + " 1"}});
        QVERIFY(c.waitClosed());
    }
    {  // a hello whose readOnly is not a boolean: refused, not taken as false (steering)
        TestClient c;
        QVERIFY(c.open(f.port(), kToken));
        c.sendJson({{"type", "hello"}, {"protocol", 1}, {"readOnly", "true"}});
        QVERIFY(c.waitClosed());
        QVERIFY(!c.waitFor("welcome", {}, 100));
    }
    {  // the token in the hello instead of the query
        TestClient c;
        QVERIFY(c.open(f.port()));
        QVERIFY(c.hello("late", kToken));
    }
    QCOMPARE(f.server->refusedConnections(), std::uint64_t{5});
    QCOMPARE(f.valueText(kSolarConstant), std::string("1361"));  // nobody steered
}

void TestRemoteServer::listenNeedsAnExplicitAddressToLeaveLoopback() {
    ListenAddress a;
    QString error;
    for (const char* text : {"8080", ":8080"}) {
        QVERIFY(parseListenAddress(QString::fromLatin1(text), a, error));
        QVERIFY(isLoopback(a.address));
        QVERIFY(!a.explicitAddress);
        QCOMPARE(a.port, quint16{8080});
    }
    QVERIFY(parseListenAddress(QStringLiteral("0.0.0.0:9000"), a, error));
    QVERIFY(a.explicitAddress);
    QVERIFY(!isLoopback(a.address));
    QVERIFY(parseListenAddress(QStringLiteral("[::1]:9000"), a, error));
    QVERIFY(isLoopback(a.address));
    QVERIFY(!parseListenAddress(QStringLiteral("example:80x"), a, error));
    QVERIFY(error.contains("80x"));
    QVERIFY(!parseListenAddress(QStringLiteral("nohost:80"), a, error));
    QVERIFY(error.contains("nohost"));

    // The default server is not reachable on this machine's other addresses.
    Fixture f;
    QVERIFY(isLoopback(f.server->address()));
    for (const QHostAddress& address : QNetworkInterface::allAddresses()) {
        if (address.isLoopback() || address.protocol() != QAbstractSocket::IPv4Protocol) continue;
        QTcpSocket probe;
        probe.connectToHost(address, f.port());
        QVERIFY2(!probe.waitForConnected(1000), qPrintable(address.toString()));
    }
}

// 10 000 malformed messages of every kind: each answered and counted, the simulation runs on
// (its clock moves after them) and the client is still served.
void TestRemoteServer::malformedFloodIsCountedAndTheRunGoesOn() {
    ServerOptions options;
    options.messagesPerSecond = 1e9;  // the flood measures the parser, not the limiter
    options.messageBurst = 1e9;
    Fixture f(options, Speed{SpeedMode::Accelerated, 20.0});
    TestClient c;
    QVERIFY(c.open(f.port(), kToken));
    QVERIFY(c.hello("flood"));
    c.sendJson({{"type", "control"}, {"id", 1}, {"action", "run"}});
    QVERIFY(c.answer(1));
    const QList<QByteArray> bad = {
        "not json",
        "[1,2,3]",
        "{\"type\":\"nonsense\"}",
        "{\"type\":\"steer\",\"action\":\"set\"}",
        "{\"type\":\"steer\",\"command\":\"explode X 1\"}",
        "{\"type\":\"subscribe\",\"fields\":7}",
        "{\"type\":\"control\",\"action\":\"fly\"}",
        "{\"type\":\"steer\",\"action\":\"set\",\"path\":\"A.B\",\"value\":{\"x\":1}}",
        QByteArray("\xff\xfe\x00garbage", 11),
        "{\"type\":\"hello\",\"protocol\":1}"};
    for (int i = 0; i < 10000; ++i)
        c.socket.sendTextMessage(QString::fromUtf8(bad[i % bad.size()]));
    QVERIFY(TestClient::waitUntil([&] { return f.server->malformedTotal() >= 10000; }, 60000));
    QCOMPARE(f.server->malformedTotal(), std::uint64_t{10000});
    QCOMPARE(f.server->clients().front().malformed, std::uint64_t{10000});
    const Nanoseconds before = f.time();
    QTest::qWait(300);
    QVERIFY(f.time() > before);  // still running
    c.messages.clear();
    c.sendJson({{"type", "ping"}, {"id", 99}});
    QVERIFY(c.waitFor("pong"));

    // With the default limits, a burst past them is refused and counted, not parsed.
    Fixture limited;
    TestClient d;
    QVERIFY(d.open(limited.port(), kToken));
    QVERIFY(d.hello("burst"));
    for (int i = 0; i < 2000; ++i) d.socket.sendTextMessage(QStringLiteral("{}"));
    QVERIFY(TestClient::waitUntil([&] {
        const ClientStatus s = limited.server->clients().front();
        return s.malformed + s.rateLimited == 2000;
    }));
    QVERIFY(limited.server->clients().front().rateLimited > 0);
}

// Every field of every message with a value of the wrong type: each message gets its one reply
// (an error, a refusal, or the ordinary answer when the wrong type reads as absent), nothing
// is steered, and the server goes on. A string with a newline would split its journal line, a
// rate of 1e-300 would overflow the frame period: both are errors.
void TestRemoteServer::wrongTypesAreAnsweredOneByOne() {
    ServerOptions options;
    options.messagesPerSecond = 1e9;
    options.messageBurst = 1e9;
    Fixture f(options);
    TestClient c;
    QVERIFY(c.open(f.port(), kToken));
    QVERIFY(c.hello("types"));
    const QList<QJsonValue> wrong = {QJsonValue::Null,
                                     true,
                                     -1.5,
                                     1e308,
                                     "",
                                     "*",
                                     "[",
                                     QJsonArray{},
                                     QJsonArray{QJsonArray{1}},
                                     QJsonObject{{"a", 1}}};
    const QStringList keys = {"protocol", "token",   "name",   "readOnly", "fields",
                              "rate",     "command", "action", "path",     "value"};
    int sent = 0;
    for (const char* type : {"hello", "subscribe", "steer", "control"}) {
        for (const QString& key : keys) {
            for (const QJsonValue& v : wrong) {
                c.sendJson({{"type", type}, {"id", ++sent}, {key, v}});
            }
        }
    }
    // These take no field: once each with all of them (a list answer is 80 KB; a hundred unread
    // would be a backlog the server drops a client for).
    for (const char* type : {"list", "ping"}) {
        QJsonObject m{{"type", type}, {"id", ++sent}};
        for (qsizetype k = 0; k < keys.size(); ++k) m.insert(keys[k], wrong[k % wrong.size()]);
        c.sendJson(m);
    }
    for (const QJsonValue& v : wrong) {
        c.sendJson({{"type", v}, {"id", ++sent}});
        c.sendJson(steer(++sent, "set", kSolarConstant, QJsonArray{v, v}));
    }
    // A path that would not journal as one word (found by tests/fuzz/fuzz_remote).
    QList<QJsonObject> refused = {steer(++sent, "set", QString(kSolarConstant) + " 5", 1000),
                                  steer(++sent, "set", QString(kSolarConstant) + "#x", 1000),
                                  steer(++sent, "set", kSolarConstant, "a\nb"),
                                  {{"type", "steer"},
                                   {"id", ++sent},
                                   {"command", "set " + QString(kSolarConstant) + " \"a\nb\""}},
                                  {{"type", "subscribe"},
                                   {"id", ++sent},
                                   {"fields", QJsonArray{kSolarConstant}},
                                   {"rate", 1e-300}}};
    for (const QJsonObject& m : refused) c.sendJson(m);
    // Replies by id (an error carries the id of the object it could not take): steering answers
    // come from the simulation thread, after later pongs.
    QHash<int, QJsonObject> replies;
    QVERIFY(TestClient::waitUntil(
        [&] {
            for (const QJsonObject& m : c.messages) {
                if (m.contains("id")) replies.insert(m.value("id").toInt(), m);
            }
            c.messages.clear();
            return replies.size() == sent;
        },
        20000));
    QVERIFY(!c.closed);
    for (int id = sent - static_cast<int>(refused.size()) + 1; id <= sent; ++id) {
        QCOMPARE(replies.value(id).value("type").toString(), QStringLiteral("error"));
    }
    QCOMPARE(f.valueText(kSolarConstant), std::string("1361"));
    QVERIFY(f.server->malformedTotal() > 0);
    c.sendJson({{"type", "ping"}, {"id", 0}});
    QVERIFY(c.waitFor("pong"));
}

void TestRemoteServer::oversizedMessageClosesOnlyThatClient() {
    Fixture f;
    TestClient big, other;
    QVERIFY(big.open(f.port(), kToken));
    QVERIFY(other.open(f.port(), kToken));
    QVERIFY(big.hello("big"));
    QVERIFY(other.hello("other"));
    big.socket.sendTextMessage(QString(200 * 1024, QLatin1Char('x')));
    QVERIFY(big.waitClosed());
    QCOMPARE(static_cast<int>(big.closeCode),
             static_cast<int>(QWebSocketProtocol::CloseCodeTooMuchData));
    other.sendJson({{"type", "ping"}, {"id", 1}});
    QVERIFY(other.waitFor("pong"));
}

// A client that never reads (a 4 KiB receive buffer, nothing taken from it) while frames of
// every field pile up for it is disconnected once its backlog passes the limit, rather than
// growing the server's memory; another client is served throughout.
void TestRemoteServer::aClientThatNeverReadsIsDisconnected() {
    ServerOptions options;
    options.maxPendingBytes = std::numeric_limits<qint64>::max();  // every frame queued
    options.maxBacklogBytes = 256 * 1024;
    Fixture f(options);
    TestClient other;
    QVERIFY(other.open(f.port(), kToken));
    QVERIFY(other.hello("other"));

    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    QVERIFY(fd >= 0);
    const int small = 4096;
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(f.port());
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    QCOMPARE(::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
    auto write = [fd](const QByteArray& bytes) {
        return ::send(fd, bytes.constData(), static_cast<std::size_t>(bytes.size()), 0) ==
               bytes.size();
    };
    QVERIFY(write("GET /ws?token=" + kToken.toLatin1() +
                  " HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: "
                  "Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                  "Sec-WebSocket-Version: 13\r\n\r\n"));
    QTest::qWait(200);  // the handshake done; its answer is left unread with everything else
    // A masked text frame (RFC 6455 5.2) under 126 bytes, the mask zero: the payload as it is.
    auto frame = [](const QByteArray& text) {
        QByteArray out("\x81", 1);
        out += static_cast<char>(0x80 | text.size());
        return out + QByteArray(4, '\0') + text;
    };
    QVERIFY(write(frame(R"({"type":"hello","protocol":1,"name":"sluggish"})")));
    QVERIFY(write(frame(R"({"type":"subscribe","fields":["*"],"rate":60})")));
    QVERIFY(TestClient::waitUntil([&] { return f.server->clients().size() == 2; }));
    QVERIFY(TestClient::waitUntil([&] { return f.server->clients().size() == 1; }, 20000));
    QCOMPARE(f.server->clients().front().name, QStringLiteral("other"));
    ::close(fd);
    other.sendJson({{"type", "ping"}, {"id", 1}});
    QVERIFY(other.waitFor("pong"));
}

// A drag sends a value per move; the client vanishes (no close handshake) after the last one.
// The last value sent is the one applied, and the run goes on.
void TestRemoteServer::vanishingMidDragLeavesTheLastValue() {
    Fixture f({}, Speed{SpeedMode::Accelerated, 10.0});
    {
        TestClient dragger;
        QVERIFY(dragger.open(f.port(), kToken));
        QVERIFY(dragger.hello("dragger"));
        dragger.sendJson({{"type", "control"}, {"id", 1}, {"action", "run"}});
        QVERIFY(dragger.answer(1));
        for (int i = 0; i < 100; ++i) {
            dragger.sendJson(steer(100 + i, "set", kSolarConstant, 1300.0 + i * 0.25));
        }
        dragger.socket.flush();
        QVERIFY(dragger.answer(198));  // the server has all but perhaps the last one
        dragger.socket.abort();
    }
    QVERIFY(TestClient::waitUntil([&] { return f.server->clients().isEmpty(); }));
    QVERIFY(TestClient::waitUntil([&] { return f.valueText(kSolarConstant) == "1324.75"; }));
    const Nanoseconds before = f.time();
    QTest::qWait(300);
    QVERIFY(f.time() > before);
}

// A remote session's journal, written with its senders, reads back with the ordinary journal
// reader and replays in leme-cli run to the same bits as the live run (reference: the live
// run's final values).
void TestRemoteServer::remoteJournalReplaysToTheSameBits() {
    const Nanoseconds end = 20'000'000'000;
    const std::vector<std::string> watched = {"SCDynamics.SCDyn_Y_Attitude_J",
                                              "SCDynamics.SCDyn_Y_Rate_B",
                                              "Controller.Ctrl_Y_PointingError", kSolarConstant};
    std::string journalText;
    std::vector<std::string> live;
    {
        Fixture f({}, Speed{SpeedMode::Accelerated, 10.0}, end);
        TestClient c;
        QVERIFY(c.open(f.port(), kToken));
        QVERIFY(c.hello("alice"));
        c.sendJson({{"type", "subscribe"},
                    {"id", 1},
                    {"fields", QJsonArray{kSolarConstant}},
                    {"rate", 30}});
        c.sendJson({{"type", "control"}, {"id", 2}, {"action", "run"}});
        QVERIFY(c.waitFor("frame",
                          [](const QJsonObject& m) { return m.value("time").toDouble() > 2; }));
        c.sendJson(steer(3, "force", "STR.STR_Y_Valid", false));
        c.sendJson(steer(4, "set", "SCDynamics.SCDyn_U_PerturbationTorque_B",
                         QJsonArray{1e-3, -2e-3, 0.5e-3}));
        QVERIFY(c.answered(3, true));
        QVERIFY(c.answered(4, true));
        QVERIFY(c.waitFor("frame",
                          [](const QJsonObject& m) { return m.value("time").toDouble() > 6; }));
        c.sendJson(steer(5, "set", "SCDynamics.SCDyn_U_PerturbationTorque_B", QJsonArray{0, 0, 0}));
        c.sendJson(steer(6, "unforce", "STR.STR_Y_Valid", QJsonValue::Undefined));
        QVERIFY(c.answered(6, true));
        QVERIFY(c.waitFor(
            "frame",
            [](const QJsonObject& m) {
                return m.value("state").toString() == "standby" &&
                       m.value("time").toDouble() == 20.0;
            },
            20000));
        f.server->stop();
        f.simulation.stop();
        Simulator& sim = f.simulation.simulator();
        QCOMPARE(sim.simulationTime(), end);
        journalText = formatJournal(sim.journal());
        for (const auto& path : watched)
            live.push_back(path + " = " + sim.findField(path)->valueText());
    }
    QCOMPARE(std::count(journalText.begin(), journalText.end(), '\n'), 5);  // header + 4
    QVERIFY(journalText.find("# by remote:alice") != std::string::npos);
    std::vector<JournalEntry> entries;
    std::string error;
    QVERIFY2(parseJournal(journalText, "remote.journal", entries, error), error.c_str());
    QCOMPARE(entries.size(), std::size_t{4});
    QCOMPARE(entries.front().command.origin, std::string("remote:alice"));
    QVERIFY(entries.front().time > 2'000'000'000);

    QTemporaryDir dir;
    const QString journalPath = dir.filePath("remote.journal");
    std::ofstream(journalPath.toStdString()) << journalText;
    QString fieldList;
    for (const auto& path : watched) fieldList += QString::fromStdString(path) + ",";
    fieldList.chop(1);
    QProcess run;
    run.start(LEME_CLI, {"run", LEME_SOURCE_DIR "/scenarios/baseline", "--journal", journalPath,
                         "--until", "20", "--print-final", fieldList});
    QVERIFY(run.waitForFinished(60000));
    QCOMPARE(run.exitCode(), 0);
    std::istringstream lines(run.readAllStandardOutput().toStdString());
    std::vector<std::string> replayed;
    for (std::string line; std::getline(lines, line);) replayed.push_back(line);
    QCOMPARE(replayed, live);
}

// GET / is the client's index.html (reference: the file in remote/web), other paths 404, and
// /ws without an upgrade says what it is.
void TestRemoteServer::servesTheBrowserClient() {
    Fixture f;
    auto get = [&](const QByteArray& path) {
        QTcpSocket s;
        s.connectToHost(QHostAddress::LocalHost, f.port());
        if (!TestClient::waitUntil([&] { return s.state() == QAbstractSocket::ConnectedState; })) {
            return QByteArray();
        }
        s.write("GET " + path + " HTTP/1.1\r\nHost: x\r\n\r\n");
        // The server is on this thread: wait with the event loop turning, until it hangs up.
        QByteArray all;
        TestClient::waitUntil([&] {
            all += s.readAll();
            return s.state() == QAbstractSocket::UnconnectedState;
        });
        return all + s.readAll();
    };
    QFile index(LEME_SOURCE_DIR "/remote/web/index.html");
    QVERIFY(index.open(QIODevice::ReadOnly));
    const QByteArray page = get("/?token=x");
    QVERIFY(page.startsWith("HTTP/1.1 200 OK"));
    QVERIFY(page.endsWith(index.readAll()));
    QVERIFY(get("/app.js").contains("text/javascript"));
    QVERIFY(get("/../../etc/passwd").startsWith("HTTP/1.1 404"));
    QVERIFY(get("/nothing").startsWith("HTTP/1.1 404"));
    for (const char* directory : {"//", "/.", "leme"}) {  // the resource's folder, no file
        QVERIFY2(get(directory).startsWith("HTTP/1.1 404"), directory);
    }
    QVERIFY(get("/ws").startsWith("HTTP/1.1 426"));
}

void TestRemoteServer::tokenFileIsOwnerOnly() {
    QTemporaryDir dir;
    const QString path = dir.filePath("token");
    QString token, error;
    QVERIFY(loadOrCreateToken(path, token, error));
    QCOMPARE(token.size(), 64);
    QCOMPARE(QFile::permissions(path) &
                 ~(QFile::ReadOwner | QFile::WriteOwner | QFile::ReadUser | QFile::WriteUser),
             QFileDevice::Permissions());
    QString again;
    QVERIFY(loadOrCreateToken(path, again, error));
    QCOMPARE(again, token);
    QVERIFY(tokensEqual(token, again));
    QVERIFY(!tokensEqual(token, token.left(63) + "x"));
    // serve's own file in a shared folder: one already there (someone's, with a token they
    // know) is refused and left alone, a symbolic link too.
    QVERIFY(!createTokenFile(path, again, error));
    QVERIFY(loadOrCreateToken(path, again, error));
    QCOMPARE(again, token);
    QVERIFY(QFile::link(path, dir.filePath("link")));
    QVERIFY(!createTokenFile(dir.filePath("link"), again, error));
    QVERIFY(loadOrCreateToken(path, again, error));
    QCOMPARE(again, token);
    std::ofstream(dir.filePath("short").toStdString()) << "abc\n";
    QVERIFY(!loadOrCreateToken(dir.filePath("short"), token, error));
    QVERIFY(error.contains("short:1"));
}

// With --cert and --key the same port speaks TLS: wss:// works, plain ws:// does not, and a
// certificate that is not one is refused at start with the file's name.
void TestRemoteServer::tlsWhenACertificateIsGiven() {
    QTemporaryDir dir;
    const QString cert = dir.filePath("cert.pem"), key = dir.filePath("key.pem");
    QProcess openssl;
    openssl.start("openssl", {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key,
                              "-out", cert, "-days", "1", "-subj", "/CN=127.0.0.1"});
    if (!openssl.waitForFinished(30000) || openssl.exitCode() != 0) QSKIP("no openssl");
    ServerOptions options;
    options.certificateFile = cert;
    options.keyFile = key;
    Fixture f(options);
    QVERIFY(f.server->isSecure());
    QVERIFY(f.server->pageUrl().toString().startsWith("https://127.0.0.1:"));
    TestClient secure;
    QVERIFY(secure.open(f.port(), kToken, "wss"));
    QVERIFY(secure.hello("tls"));
    secure.sendJson(steer(1, "set", kSolarConstant, 1200.0));
    QVERIFY(secure.answered(1, true));
    TestClient plain;
    QVERIFY(!plain.open(f.port(), kToken) || !plain.hello("plain"));

    options.token = kToken;
    options.certificateFile = key;  // a key is not a certificate
    SteeringServer wrong(f.simulation.simulator(), options);
    QString error;
    QVERIFY(!wrong.start(error));
    QVERIFY2(error.contains("--cert " + key), qPrintable(error));
}

QTEST_GUILESS_MAIN(TestRemoteServer)
#include "test_remote_server.moc"
