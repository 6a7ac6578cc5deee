#include "remote/serve_command.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTimer>
#include <atomic>
#include <csignal>
#include <iostream>
#include <optional>

#include "kernel/journal.h"
#include "kernel/journal_check.h"
#include "remote/access_token.h"
#include "remote/headless_simulation.h"
#include "remote/steering_server.h"

namespace leme::remote {

namespace {

constexpr int kExitError = 2;

std::atomic<bool> stopRequested{false};
extern "C" void requestStop(int) { stopRequested = true; }

struct ServeOptions {
    std::string scenario;
    std::optional<std::string> listen;
    std::optional<std::string> tokenFile;
    std::optional<std::string> viewerTokenFile;
    bool readOnly = false;
    std::string cert;
    std::string key;
    std::optional<Speed> speed;
    bool run = false;
    std::optional<Nanoseconds> until;
    std::optional<std::string> journal;
    std::optional<std::string> writeJournal;
};

int fail(const std::string& message) {
    std::cerr << "leme-cli serve: " << message << '\n';
    return kExitError;
}

bool parseServeOptions(const std::vector<std::string>& args, ServeOptions& o, std::string& error) {
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](std::string& out) {
            if (i + 1 >= args.size()) {
                error = a + " needs a value";
                return false;
            }
            out = args[++i];
            return true;
        };
        std::string v;
        if (a == "--read-only") {
            o.readOnly = true;
        } else if (a == "--run") {
            o.run = true;
        } else if (a == "--listen" || a == "--token-file" || a == "--viewer-token-file" ||
                   a == "--cert" || a == "--key" || a == "--mode" || a == "--until" ||
                   a == "--journal" || a == "--write-journal") {
            if (!value(v)) return false;
            if (a == "--listen") o.listen = v;
            if (a == "--token-file") o.tokenFile = v;
            if (a == "--viewer-token-file") o.viewerTokenFile = v;
            if (a == "--cert") o.cert = v;
            if (a == "--key") o.key = v;
            if (a == "--journal") o.journal = v;
            if (a == "--write-journal") o.writeJournal = v;
            if (a == "--mode") {
                Speed speed;
                if (!parseSpeed(v, speed, error)) {
                    error = "--mode: " + error;
                    return false;
                }
                o.speed = speed;
            }
            if (a == "--until") {
                auto t = parseSeconds(v);
                if (!t || *t < 0) {
                    error = "--until: expected seconds >= 0, got \"" + v + "\"";
                    return false;
                }
                o.until = *t;
            }
        } else if (!a.empty() && a[0] == '-') {
            error = "unknown option " + a;
            return false;
        } else if (o.scenario.empty()) {
            o.scenario = a;
        } else {
            error = "unexpected argument " + a;
            return false;
        }
    }
    if (o.scenario.empty()) {
        error = "missing SCENARIO";
        return false;
    }
    if (o.cert.empty() != o.key.empty()) {
        error = "TLS needs both --cert FILE and --key FILE";
        return false;
    }
    return true;
}

}  // namespace

std::string serveUsage() {
    return "  leme-cli serve    SCENARIO [--listen ADDR:PORT] [--token-file FILE] [--read-only]\n"
           "                    [--viewer-token-file FILE]\n"
           "                    [--cert FILE --key FILE] [--mode afap|realtime|accelerated:F]\n"
           "                    [--run] [--until SECONDS] [--journal FILE] [--write-journal "
           "FILE]\n";
}

int commandServe(const std::vector<std::string>& args) {
    ServeOptions o;
    std::string error;
    if (!parseServeOptions(args, o, error)) return fail(error + "\nusage:\n" + serveUsage());

    ServerOptions server;
    if (o.listen) {
        QString why;
        if (!parseListenAddress(QString::fromStdString(*o.listen), server.listen, why)) {
            return fail(why.toStdString());
        }
    }
    server.readOnly = o.readOnly;
    server.certificateFile = QString::fromStdString(o.cert);
    server.keyFile = QString::fromStdString(o.key);

    int argc = 1;
    char name[] = "leme-cli";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);

    HeadlessSimulation simulation;
    const std::vector<std::string> errors = simulation.load(o.scenario);
    for (const auto& e : errors) std::cerr << e << '\n';
    if (!errors.empty()) return kExitError;
    Simulator& sim = simulation.simulator();
    if (o.journal) {
        std::vector<JournalEntry> entries;
        const std::vector<std::string> problems = checkJournalFile(sim, *o.journal, {}, entries);
        for (const auto& p : problems) std::cerr << p << '\n';
        if (!problems.empty()) return kExitError;
        sim.scheduleJournal(std::move(entries), *o.journal);
    }
    if (o.speed) sim.timeKeeper().setSpeed(*o.speed);
    if (o.until) simulation.holdAt(*o.until);

    // Without --token-file the token goes into a file of its own in the user's runtime folder,
    // removed at exit.
    QString tokenPath;
    bool removeTokenFile = false;
    if (o.tokenFile) {
        tokenPath = QString::fromStdString(*o.tokenFile);
    } else {
        const QByteArray runtime = qgetenv("XDG_RUNTIME_DIR");
        tokenPath =
            QDir(runtime.isEmpty() ? QDir::tempPath() : QString::fromLocal8Bit(runtime))
                .filePath(
                    QStringLiteral("leme-serve-%1.token").arg(QCoreApplication::applicationPid()));
        removeTokenFile = true;
    }
    QString why;
    const bool tokenMade = o.tokenFile ? loadOrCreateToken(tokenPath, server.token, why)
                                       : createTokenFile(tokenPath, server.token, why);
    if (!tokenMade) return fail(why.toStdString());
    // However serve ends, a token file it made itself does not outlive it.
    struct RemoveFile {
        QString path;
        ~RemoveFile() {
            if (!path.isEmpty()) QFile::remove(path);
        }
    } removeToken{removeTokenFile ? tokenPath : QString()};
    if (o.viewerTokenFile &&
        !loadOrCreateToken(QString::fromStdString(*o.viewerTokenFile), server.viewerToken, why)) {
        return fail(why.replace(QLatin1String("--token-file"), QLatin1String("--viewer-token-file"))
                        .toStdString());
    }

    SteeringServer steeringServer(sim, server);
    if (!steeringServer.start(why)) return fail(why.toStdString());
    simulation.start();
    if (o.run) sim.post(ControlCommand{RunRequest::Run, std::nullopt});

    if (server.listen.explicitAddress && !isLoopback(server.listen.address)) {
        std::cerr << "leme-cli serve: warning: listening on "
                  << server.listen.address.toString().toStdString()
                  << ", reachable from other machines: anyone with the token can steer"
                  << (steeringServer.isSecure() ? ""
                                                : ", and without --cert the traffic is plain text")
                  << '\n';
    }
    std::cout << "serving " << o.scenario << " at "
              << steeringServer.pageUrl().toString().toStdString() << "\n  websocket "
              << (steeringServer.isSecure() ? "wss" : "ws") << "://"
              << steeringServer.address().toString().toStdString() << ':' << steeringServer.port()
              << "/ws\n  token " << server.token.toStdString() << " (in " << tokenPath.toStdString()
              << ")\n";
    if (o.viewerTokenFile) {
        std::cout << "  watch only at " << steeringServer.viewerPageUrl().toString().toStdString()
                  << " (token in " << *o.viewerTokenFile << ")\n";
    }
    std::cout << std::flush;

    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    QTimer stopPoll;
    QObject::connect(&stopPoll, &QTimer::timeout, &app, [] {
        if (stopRequested) QCoreApplication::quit();
    });
    stopPoll.start(50);
    app.exec();

    steeringServer.stop();
    simulation.stop();  // the journal is read on this thread only once the loop has exited
    int exitCode = 0;
    if (o.writeJournal) {
        if (Result r = writeJournalFile(*o.writeJournal, sim.journal()); !r) {
            exitCode = fail("--write-journal " + r.message);
        }
    }
    std::cerr << "leme-cli serve: stopped at t=" << formatSeconds(sim.simulationTime())
              << " s; commands applied: " << sim.journal().size()
              << "; malformed messages: " << steeringServer.malformedTotal() << '\n';
    return exitCode;
}

}  // namespace leme::remote
