// leme-soak (issue 21): the workbench on scenarios/baseline at AFAP for a long time, with a
// seeded scripted user doing one random thing every 0.2-1 s of wall time through the same code
// paths a user's clicks take: steering random compatible fields (the model tree's steer(), the
// console's execute(), a bound widget's change), undo and redo, docks shown and hidden, widgets
// bound and unbound, plots, snapshots stored (File > Store snapshot, its file dialog answered)
// and restored, sessions recorded (File > Record session, its dialogs answered), played back and
// branched (the history panel), hold/run/step and the pace. Every minute it prints one line:
// elapsed, simulated time, actions per kind, refusals, VmRSS and the worst lateness of a 10 ms
// GUI timer in that minute (measured all along, as tests/gui/gui_test_support.h's
// measureStalls does over a shorter span; the workbench's own and on the wall clock). At the
// end a summary. Exit status 0 unless a crash, an exception or an assertion (a refused command
// or a kernel error is not a failure).
//
//   leme-soak --minutes 30 --seed 1 [--report FILE] [--with-3d] [--keep DIR]
//
// bench/soak/README.md has the command lines (offscreen, xvfb, the asan-ubsan build).

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/gui/main_window.h"
#include "app/gui/simulation_worker.h"
#include "bench/soak/soak.h"
#include "bench/soak/soak_measure.h"

using namespace leme;
using namespace leme::gui;
using namespace leme::soak;

namespace {

constexpr int kSettleMs = 1000;

int usage() {
    std::fprintf(
        stderr,
        "usage: leme-soak [--minutes M] [--seed N] [--report FILE] [--with-3d] [--keep DIR]\n"
        "  --minutes M   wall minutes to run (default 30; fractions allowed)\n"
        "  --seed N      the scripted user's std::mt19937 seed (default 1)\n"
        "  --report FILE the minute lines and the summary, also written to FILE\n"
        "  --with-3d     also show and hide the 3D docks (software GL is slow)\n"
        "  --keep DIR    work (snapshots, sessions, settings) in DIR and keep it\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (arg == "--minutes") {
            const char* v = next();
            if (!v) return usage();
            options.minutes = std::atof(v);
        } else if (arg == "--seed") {
            const char* v = next();
            if (!v) return usage();
            options.seed = unsigned(std::strtoul(v, nullptr, 10));
        } else if (arg == "--report") {
            const char* v = next();
            if (!v) return usage();
            options.report = QString::fromLocal8Bit(v);
        } else if (arg == "--keep") {
            const char* v = next();
            if (!v) return usage();
            options.keep = QString::fromLocal8Bit(v);
        } else if (arg == "--with-3d") {
            options.with3d = true;
        } else {
            return usage();
        }
    }
    if (!(options.minutes > 0)) return usage();

    qInstallMessageHandler(messageHandler);
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    SoakApplication app(argc, argv);

    // Settings, snapshots and sessions in a folder of the soak's own: the user's layout is
    // neither read nor changed.
    QTemporaryDir temporary;
    QString work = options.keep;
    if (work.isEmpty()) {
        if (!temporary.isValid()) {
            std::fprintf(stderr, "soak: no temporary folder\n");
            return 1;
        }
        work = temporary.path();
    } else if (!QDir().mkpath(work)) {
        std::fprintf(stderr, "soak: cannot make %s\n", qPrintable(work));
        return 1;
    }
    work = QDir(work).absolutePath();
    QCoreApplication::setOrganizationName(QStringLiteral("LemeSoak"));
    QCoreApplication::setApplicationName(QStringLiteral("leme-soak"));
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                       QDir(work).filePath(QStringLiteral("settings")));

    const QString scenario =
        QDir(QStringLiteral(LEME_SOURCE_DIR)).filePath(QStringLiteral("scenarios/baseline"));
    MainWindow window;
    window.setReportErrorsToStderr(true);  // message boxes would wait for a click
    window.show();
    {
        QSignalSpy loaded(&window, &MainWindow::scenarioLoaded);
        window.openScenario(scenario);
        if (!loaded.wait(120000) || !loaded.front().front().toBool()) {
            std::fprintf(stderr, "soak: %s did not load\n", qPrintable(scenario));
            return 1;
        }
    }
    // The first screen opens its 3D docks under a display: without --with-3d they are closed,
    // as the stall test measures without them.
    if (!options.with3d) {
        for (const char* name : {"AttitudeDock", "OrbitDock"})
            if (auto* dock = window.findChild<QDockWidget*>(QLatin1String(name))) dock->hide();
    }
    window.worker()->setSpeed(Speed{});
    if (window.worker()->state() != SimulatorState::Executing) window.runHoldAction()->trigger();
    // The measurement starts once the window has laid itself out without the 3D docks (a first
    // layout of the whole window, 50 ms of the GUI thread): the soak's setup, not a user's action.
    QTest::qWait(kSettleMs);

    Soak soak(window, options, work, scenario);
    soak.start();
    const int code = app.exec();
    if (!options.keep.isEmpty())
        std::printf("soak: the work folder %s is kept\n", qPrintable(work));
    return soak.finished() ? code : 1;
}
