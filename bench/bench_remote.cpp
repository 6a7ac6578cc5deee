// Remote steering over loopback (issue 19), on the baseline. Usage:
//   bench_remote [SAMPLES] [SECONDS] [MODE]
// MODE is realtime (the default) or afap (the simulation takes a core as fast as it can).
// 1. Latency: a client subscribed at 60 frames a second sets SunIrr_P_SolarConstant to a new
//    value SAMPLES times; for each, the wall time from the send to its answer and to the first
//    frame that shows the value (median, 95th percentile, largest, in ms).
// 2. Frames: 10 clients each subscribed to 20 fields at 60 frames a second for SECONDS; the
//    frames each received per second (mean, smallest) and the whole.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QWebSocket>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kernel/field.h"
#include "kernel/time_keeper.h"
#include "remote/headless_simulation.h"
#include "remote/steering_server.h"

namespace {

using namespace leme;
using namespace leme::remote;

const QString kToken = QStringLiteral("bench-token-bench-token-bench-token");
const QString kField = QStringLiteral("SunIrradiance.SunIrr_P_SolarConstant");

void spinUntil(const std::function<bool()>& done, int ms) {
    // Blocking for events, not polling: a busy loop here would take the core the simulation and
    // the server share on a small machine.
    QElapsedTimer t;
    t.start();
    QEventLoop loop;
    while (!done() && t.elapsed() < ms) loop.processEvents(QEventLoop::WaitForMoreEvents);
}

struct Client {
    QWebSocket socket;
    std::function<void(const QJsonObject&)> onMessage;
    bool welcomed = false;

    void open(quint16 port, const QString& name) {
        QObject::connect(&socket, &QWebSocket::textMessageReceived, [this](const QString& text) {
            const QJsonObject m = QJsonDocument::fromJson(text.toUtf8()).object();
            if (m.value("type").toString() == "welcome") welcomed = true;
            if (onMessage) onMessage(m);
        });
        QObject::connect(&socket, &QWebSocket::connected, [this, name] {
            send({{"type", "hello"}, {"protocol", 1}, {"name", name}});
        });
        socket.open(QUrl(QStringLiteral("ws://127.0.0.1:%1/ws?token=%2").arg(port).arg(kToken)));
        spinUntil([this] { return welcomed; }, 5000);
    }
    void send(const QJsonObject& m) {
        socket.sendTextMessage(QString::fromUtf8(QJsonDocument(m).toJson(QJsonDocument::Compact)));
    }
};

struct Stats {
    double median, p95, max;
};
Stats stats(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 95 / 100)], v.back()};
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const int samples = argc > 1 ? std::atoi(argv[1]) : 200;
    const int seconds = argc > 2 ? std::atoi(argv[2]) : 5;

    HeadlessSimulation simulation;
    if (auto errors = simulation.load(LEME_SOURCE_DIR "/scenarios/baseline"); !errors.empty()) {
        std::fprintf(stderr, "%s\n", errors.front().c_str());
        return 2;
    }
    const std::string mode = argc > 3 ? argv[3] : "realtime";
    Speed speed;
    std::string why;
    if (!parseSpeed(mode, speed, why)) {
        std::fprintf(stderr, "MODE: %s\n", why.c_str());
        return 2;
    }
    simulation.simulator().timeKeeper().setSpeed(speed);
    ServerOptions options;
    options.token = kToken;
    SteeringServer server(simulation.simulator(), options);
    QString error;
    if (!server.start(error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 2;
    }
    simulation.start();
    simulation.simulator().post(ControlCommand{RunRequest::Run, std::nullopt});

    // 1. Latency.
    Client pilot;
    QElapsedTimer clock;
    clock.start();
    double wanted = 0.0;
    qint64 sentAt = 0, answeredAt = -1, seenAt = -1;
    pilot.onMessage = [&](const QJsonObject& m) {
        const QString type = m.value("type").toString();
        if (type == "answer" && m.value("id").toInt() == 2) answeredAt = clock.nsecsElapsed();
        if (type == "frame" && seenAt < 0 &&
            m.value("values").toObject().value(kField).toDouble() == wanted) {
            seenAt = clock.nsecsElapsed();
        }
    };
    pilot.open(server.port(), "pilot");
    pilot.send({{"type", "subscribe"}, {"id", 1}, {"fields", QJsonArray{kField}}, {"rate", 60}});
    std::vector<double> toAnswer, toFrame;
    for (int i = 0; i < samples; ++i) {
        wanted = 1300.0 + i;
        answeredAt = seenAt = -1;
        sentAt = clock.nsecsElapsed();
        pilot.send(
            {{"type", "steer"}, {"id", 2}, {"action", "set"}, {"path", kField}, {"value", wanted}});
        spinUntil([&] { return answeredAt >= 0 && seenAt >= 0; }, 2000);
        if (answeredAt < 0 || seenAt < 0) {
            std::fprintf(stderr, "sample %d timed out\n", i);
            return 2;
        }
        toAnswer.push_back(static_cast<double>(answeredAt - sentAt) * 1e-6);
        toFrame.push_back(static_cast<double>(seenAt - sentAt) * 1e-6);
    }
    const Stats a = stats(toAnswer), f = stats(toFrame);
    std::printf("latency over loopback, %d commands, baseline at %s, frames at 60/s:\n", samples,
                mode.c_str());
    std::printf("  command -> answer:   median %.2f ms  p95 %.2f ms  max %.2f ms\n", a.median,
                a.p95, a.max);
    std::printf("  command -> in frame: median %.2f ms  p95 %.2f ms  max %.2f ms\n", f.median,
                f.p95, f.max);

    // The simulated seconds a wall second, read on the simulation thread.
    auto simulatedRate = [&](int ms) {
        auto now = [&] {
            Nanoseconds t = 0;
            simulation.simulator()
                .post([&t](Simulator& sim) {
                    t = sim.simulationTime();
                    return Result::success();
                })
                .wait();
            return t;
        };
        const Nanoseconds start = now();
        spinUntil([] { return false; }, ms);
        return static_cast<double>(now() - start) / 1e9 / (ms / 1000.0);
    };
    pilot.socket.close();
    spinUntil([] { return false; }, 200);
    const double alone = simulatedRate(seconds * 1000);

    // 2. Frames to 10 clients.
    std::vector<std::unique_ptr<Client>> clients;
    std::vector<int> frames(10, 0);
    QJsonArray twenty;
    for (std::size_t i = 0; i < 20; ++i) {
        twenty.append(QString::fromStdString(simulation.simulator().fields()[i * 7]->path()));
    }
    for (int i = 0; i < 10; ++i) {
        auto c = std::make_unique<Client>();
        c->onMessage = [&frames, i](const QJsonObject& m) {
            if (m.value("type").toString() == "frame") ++frames[static_cast<std::size_t>(i)];
        };
        c->open(server.port(), QStringLiteral("watcher-%1").arg(i));
        c->send({{"type", "subscribe"}, {"id", 1}, {"fields", twenty}, {"rate", 60}});
        clients.push_back(std::move(c));
    }
    spinUntil([] { return false; }, 500);
    std::fill(frames.begin(), frames.end(), 0);
    const double watched = simulatedRate(seconds * 1000);
    int total = 0;
    for (int n : frames) total += n;
    const int smallest = *std::min_element(frames.begin(), frames.end());
    std::printf("frames to 10 clients (20 fields each, asked 60/s) over %d s:\n", seconds);
    std::printf("  per client: mean %.1f/s  smallest %.1f/s; all clients %.1f/s\n",
                total / 10.0 / seconds, static_cast<double>(smallest) / seconds,
                static_cast<double>(total) / seconds);
    std::printf("simulated seconds a wall second: %.1f with no client, %.1f with the 10\n", alone,
                watched);
    server.stop();
    simulation.stop();
    return 0;
}
