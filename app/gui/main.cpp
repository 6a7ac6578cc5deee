// leme: the steering workbench.
// `leme [SCENARIO|SESSION] [--with-3d] [--journal FILE] [--screenshot FILE --after SECONDS]`.

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <iostream>

#include "app/gui/main_window.h"
#include "app/gui/screenshot_run.h"
#include "app/gui/translations.h"
#include "kernel/sim_time.h"

int main(int argc, char* argv[]) {
    QApplication application(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Leme"));
    QApplication::setApplicationName(QStringLiteral("leme"));
    QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
    leme::gui::installTranslations(application);

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "Steer a running spacecraft simulation."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        QStringLiteral("scenario"),
        QApplication::translate(
            "main", "Scenario folder, .leme file or session folder (default: the baseline)."));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QApplication::translate("main",
                                "Grab the whole window to FILE and quit (with the scenario's own "
                                "layout, as a new user sees it)."),
        QStringLiteral("FILE"));
    const QCommandLineOption after(
        QStringLiteral("after"),
        QApplication::translate("main", "Simulated seconds to run (AFAP) before the screenshot."),
        QStringLiteral("SECONDS"), QStringLiteral("0"));
    const QCommandLineOption with3d(
        QStringLiteral("with-3d"),
        QApplication::translate("main",
                                "Open the attitude and orbit docks (closed by default: without a "
                                "GPU they are drawn in software)."));
    const QCommandLineOption journal(
        QStringLiteral("journal"),
        QApplication::translate("main",
                                "Replay the steering journal FILE on the scenario once it is "
                                "open (checked whole first, as leme-cli run --journal does)."),
        QStringLiteral("FILE"));
    parser.addOption(journal);
    parser.addOption(screenshot);
    parser.addOption(after);
    parser.addOption(with3d);
    parser.process(application);

    const QStringList positional = parser.positionalArguments();
    const QString scenario =
        positional.isEmpty()
            ? QDir(QStringLiteral(LEME_SOURCE_DIR)).filePath(QStringLiteral("scenarios/baseline"))
            : positional.front();
    bool afterOk = false;
    const double afterSeconds = parser.value(after).toDouble(&afterOk);
    if (!afterOk || afterSeconds < 0) {
        std::cerr << "leme: --after needs a number of seconds, got \""
                  << parser.value(after).toStdString() << "\"\n";
        return 2;
    }

    // A screenshot shows what a new user sees (the scenario's own workbench.ini, not this user's
    // layout), and leaves this user's settings as they were.
    QTemporaryDir freshSettings;
    if (parser.isSet(screenshot)) {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, freshSettings.path());
    }
    // The 3D docks copy their rendered image into the window only for screenshots (a window
    // grab cannot see Qt 3D's native surfaces, and the copy costs a software-GL readback).
    application.setProperty("leme.screenshot", parser.isSet(screenshot));
    leme::gui::MainWindow window;
    // Before the screenshot's run starts, so the journal's first commands are in time.
    if (parser.isSet(journal)) {
        const QString file = QFileInfo(parser.value(journal)).absoluteFilePath();
        QObject::connect(&window, &leme::gui::MainWindow::scenarioLoaded, &window,
                         [&window, file](bool ok) {
                             if (ok) window.replayJournal(file);
                         });
    }
    if (parser.isSet(screenshot)) {
        window.setReportErrorsToStderr(true);
        new leme::gui::ScreenshotRun(window, parser.value(screenshot),
                                     leme::secondsToNanoseconds(afterSeconds));
    }
    window.show();
    if (parser.isSet(with3d)) {
        // After each load: opening a scenario restores its saved layout.
        QObject::connect(&window, &leme::gui::MainWindow::scenarioLoaded, &window, [&window] {
            for (const char* name : {"AttitudeDock", "OrbitDock"}) {
                if (auto* dock = window.findChild<QDockWidget*>(QLatin1String(name))) dock->show();
            }
        });
    }
    QTimer::singleShot(0, &window, [&window, scenario] { window.openPath(scenario); });
    return QApplication::exec();
}
