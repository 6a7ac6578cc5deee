#include "app/gui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QTreeView>
#include <QUndoStack>
#include <iostream>
#include <memory>
#include <utility>

#include "app/gui/binding/bindings_feature.h"
#include "app/gui/breakpoints/breakpoints_feature.h"
#include "app/gui/dock_arrangement.h"
#include "app/gui/history/history_feature.h"
#include "app/gui/history/history_panel.h"
#include "app/gui/history/session_controller.h"
#include "app/gui/layout_store.h"
#include "app/gui/plots/plots_feature.h"
#include "app/gui/scheduler/scheduler_feature.h"
#include "app/gui/scripts/scripts_feature.h"
#include "app/gui/serial_obc/serial_obc_feature.h"
#include "app/gui/share/share_feature.h"
#include "app/gui/simulation_status.h"
#include "app/gui/simulation_worker.h"
#include "app/gui/steering/steering_controller.h"
#include "app/gui/thermal/thermal_feature.h"
#include "app/gui/views3d/views3d_feature.h"
#include "kernel/field.h"
#include "kernel/journal_check.h"
#include "kernel/model.h"
#include "kernel/scenario_loader.h"
#include "kernel/scenario_parser.h"
#include "kernel/snapshot_file.h"
#include "views/console_panel.h"
#include "views/event_log_panel.h"
#include "views/model_tree_model.h"
#include "views/model_tree_panel.h"

namespace leme::gui {

namespace {
constexpr int kMaxRecentFiles = 8;
constexpr int kStatusMessageMs = 6000;
// Undo entries kept: a drag or a multi-field change is one entry, so 1000 are hours of hands-on
// steering; an entry is a few hundred bytes, so a long session cannot grow the stack for ever.
constexpr int kUndoLimit = 1000;
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("LemeMainWindow"));
    setWindowTitle(tr("Leme"));
    worker_ = new SimulationWorker(this);
    // First, so the window's own setup of a loaded scenario precedes the bindings and sessions.
    connect(worker_, &SimulationWorker::loaded, this, &MainWindow::onLoaded);
    treeModel_ = new views::ModelTreeModel(this);
    undo_ = new QUndoStack(this);
    undo_->setUndoLimit(kUndoLimit);  // only while the stack is empty
    // Every entry point steers through this one path (undo, playback refusal, answers).
    steering_ = new SteeringController(*worker_, *undo_, this);
    connect(steering_, &SteeringController::answered, this,
            [this](const SteeringCommand& command, bool ok, const QString& message) {
                showSteeringAnswer(command, ok, message);
            });
    connect(steering_, &SteeringController::refusedInPlayback, this, &MainWindow::offerBranchHere);
    // A value the tree refuses before sending it (it does not read as one) has no kernel answer:
    // the status bar says so too (a kernel refusal comes here with the same text).
    connect(treeModel_, &views::ModelTreeModel::steeringAnswered, this,
            [this](const SteeringCommand&, bool ok, const QString& message) {
                if (!ok) statusBar()->showMessage(tr("Refused: %1").arg(message), kStatusMessageMs);
            });

    bus_ = new WorkbenchBus(this);
    createActions();
    createDocks();
    createFeatures();
    createToolBar();
    status_ = new SimulationStatus(this);
    statusBar()->addPermanentWidget(status_);

    createMenus();
    connect(worker_, &SimulationWorker::frameReady, this, &MainWindow::onFrame);
    connect(worker_, &SimulationWorker::logEntries, logPanel_, &views::EventLogPanel::append);
    connect(worker_, &SimulationWorker::breakpointHit, this, &MainWindow::onBreakpoint);
    // A live link or unlink: the tree's dependency view reads the graph again, on the
    // simulation thread (the GUI never reads the simulator while it runs).
    connect(worker_, &SimulationWorker::topologyChanged, this, [this] {
        auto map = std::make_shared<views::ModelTreeModel::DependencyMap>();
        QPointer<views::ModelTreeModel> tree(treeModel_);
        worker_->runTask(
            [map](Simulator& sim) {
                *map = views::ModelTreeModel::readDependencies(sim);
                return Result::success();
            },
            [map, tree](const Result& result) {
                if (tree && result.ok) tree->setDependencies(std::move(*map));
            });
    });
    // The state (running, held) is read from the kernel, which holds by itself on a breakpoint
    // or after a step; the frame timer's pace is enough.
    auto* stateTimer = new QTimer(this);
    stateTimer->setInterval(100);
    connect(stateTimer, &QTimer::timeout, this, &MainWindow::refreshState);
    stateTimer->start();

    resize(1280, 800);
    defaultLayout_ = saveState();
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    rebuildRecentMenu();
    refreshState();
}

MainWindow::~MainWindow() { worker_->close(); }

void MainWindow::createActions() {
    open_ =
        new QAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open scenario…"), this);
    open_->setShortcut(QKeySequence::Open);
    connect(open_, &QAction::triggered, this, &MainWindow::chooseScenario);

    storeSnapshot_ = new QAction(QIcon::fromTheme(QStringLiteral("document-save")),
                                 tr("&Store snapshot…"), this);
    storeSnapshot_->setShortcut(QKeySequence::Save);
    connect(storeSnapshot_, &QAction::triggered, this, &MainWindow::storeSnapshot);
    restoreSnapshot_ = new QAction(QIcon::fromTheme(QStringLiteral("document-revert")),
                                   tr("&Restore snapshot…"), this);
    restoreSnapshot_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    connect(restoreSnapshot_, &QAction::triggered, this, &MainWindow::chooseSnapshot);

    runHold_ =
        new QAction(QIcon::fromTheme(QStringLiteral("media-playback-start")), tr("&Run"), this);
    runHold_->setShortcut(QKeySequence(Qt::Key_Space));
    runHold_->setToolTip(tr("Run or hold the simulation (Space)"));
    connect(runHold_, &QAction::triggered, this, &MainWindow::toggleRun);
    step_ = new QAction(QIcon::fromTheme(QStringLiteral("media-skip-forward")), tr("S&tep"), this);
    step_->setShortcut(QKeySequence(Qt::Key_Period));
    step_->setToolTip(tr("Run the next scheduled instant, then hold (.)"));
    connect(step_, &QAction::triggered, worker_, &SimulationWorker::step);

    modes_ = new QActionGroup(this);
    afap_ = modes_->addAction(tr("As fast as possible"));
    realTime_ = modes_->addAction(tr("Real time"));
    accelerated_ = modes_->addAction(tr("Accelerated"));
    for (QAction* mode : modes_->actions()) {
        mode->setCheckable(true);
        connect(mode, &QAction::triggered, this, &MainWindow::applySpeed);
    }
    afap_->setChecked(true);
    factor_ = new QDoubleSpinBox(this);
    factor_->setRange(Speed::kMinFactor, Speed::kMaxFactor);
    factor_->setDecimals(2);
    factor_->setValue(10.0);
    factor_->setPrefix(QStringLiteral("× "));
    factor_->setToolTip(tr("Acceleration factor: simulated seconds per wall second"));
    factor_->setKeyboardTracking(false);
    connect(factor_, &QDoubleSpinBox::valueChanged, this, [this] {
        if (accelerated_->isChecked()) applySpeed();
    });

    openSession_ = new QAction(tr("Open &session…"), this);
    openSession_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    openSession_->setToolTip(tr("Open a recorded session folder: its history tree and playback"));
    connect(openSession_, &QAction::triggered, this, &MainWindow::chooseSession);
    recordSession_ = new QAction(tr("Record s&ession…"), this);
    recordSession_->setToolTip(
        tr("Record the run from now on into a session folder (history tree, playback, branches)"));
    connect(recordSession_, &QAction::triggered, this, &MainWindow::recordSession);

    replayJournal_ = new QAction(tr("Replay &journal…"), this);
    replayJournal_->setToolTip(
        tr("Schedule the commands of a journal file on this run (checked whole first)"));
    connect(replayJournal_, &QAction::triggered, this, &MainWindow::chooseJournal);

    needsScenario_ = {storeSnapshot_, restoreSnapshot_, replayJournal_, runHold_,
                      step_,          recordSession_};
}

void MainWindow::createDocks() {
    // The tree is the main work area; the log and the console dock around it.
    treePanel_ = new views::ModelTreePanel(treeModel_, this);
    setCentralWidget(treePanel_);
    logPanel_ = new views::EventLogPanel(this);
    console_ = new views::ConsolePanel(this);
    QDockWidget* log = addPanel(logPanel_, tr("Event log"), QStringLiteral("EventLogDock"),
                                Qt::BottomDockWidgetArea);
    QDockWidget* console =
        addPanel(console_, tr("Console"), QStringLiteral("ConsoleDock"), Qt::BottomDockWidgetArea);
    splitDockWidget(log, console, Qt::Horizontal);
    resizeDocks({log}, {280}, Qt::Vertical);
    resizeDocks({log, console}, {640, 640}, Qt::Horizontal);
    // What the model tree asks of the features.
    connect(treePanel_, &views::ModelTreePanel::plotRequested, bus_, &WorkbenchBus::plotRequested);
    connect(treePanel_, &views::ModelTreePanel::breakpointRequested, bus_,
            &WorkbenchBus::breakpointRequested);
    connect(treePanel_, &views::ModelTreePanel::bindRequested, bus_, &WorkbenchBus::bindRequested);
}

void MainWindow::createFeatures() {
    WorkbenchContext context;
    context.window = this;
    context.worker = worker_;
    context.steering = steering_;
    context.sender = steering_;
    context.tree = treePanel_;
    context.undo = undo_;
    context.bus = bus_;
    // Unchecked: a session follows the outcome of its scenario's load (SimulationWorker::loaded).
    context.openScenario = [this](const QString& scenario) { load(scenario); };
    features_.push_back(new plots::PlotsFeature(context));
    features_.push_back(new views3d::Views3DFeature(context));
    features_.push_back(new scheduler::SchedulerFeature(context));
    features_.push_back(new serial_obc::SerialObcFeature(context));
    features_.push_back(new thermal::ThermalFeature(context));
    features_.push_back(new scripts::ScriptsFeature(context));
    features_.push_back(new breakpoints::BreakpointsFeature(context));
    // The sessions before the bindings: both follow a load, the session's node first.
    history_ = new HistoryFeature(context);
    features_.push_back(history_);
    features_.push_back(new binding::BindingsFeature(context));
    features_.push_back(new share::ShareFeature(context));
    for (WorkbenchFeature* feature : features_) {
        connect(feature, &WorkbenchFeature::dockAdded, this, [this](QDockWidget* dock) {
            // After the dock it follows (another plot after the plots), else at the end.
            const auto actions = viewMenu_->actions();
            const qsizetype at = actions.indexOf(lastDockAction_);
            QAction* before = at >= 0 && at + 1 < actions.size() ? actions[at + 1] : nullptr;
            viewMenu_->insertAction(before, dock->toggleViewAction());
            lastDockAction_ = dock->toggleViewAction();
        });
    }
    // The event log stays the tab in front; File > Open session raises the history.
    if (auto* log = findChild<QDockWidget*>(QStringLiteral("EventLogDock"))) log->raise();
    connectSessions();
}

binding::BindingManager* MainWindow::bindings() const {
    return feature<binding::BindingsFeature>()->manager();
}

SessionController* MainWindow::sessions() const { return history_->sessions(); }

HistoryPanel* MainWindow::historyPanel() const { return history_->panel(); }

void MainWindow::connectSessions() {
    SessionController* sessions = history_->sessions();
    connect(sessions, &SessionController::opened, this, [this](bool ok, const QString& message) {
        if (ok) {
            addRecent(history_->sessions()->directory());
            setWindowTitle(
                tr("%1 — Leme").arg(QFileInfo(history_->sessions()->directory()).fileName()));
            history_->dock()->show();
            history_->dock()->raise();
            return;
        }
        statusBar()->showMessage(tr("Could not open the session: %1").arg(message));
        if (errorsToStderr_) {
            std::cerr << "leme: cannot open the session: " << message.toStdString() << '\n';
        } else {
            QMessageBox::warning(this, tr("Open session"),
                                 tr("The session could not be opened: %1").arg(message));
        }
    });
    connect(sessions, &SessionController::failed, this, [this](const QString& message) {
        statusBar()->showMessage(tr("Session: %1").arg(message), kStatusMessageMs);
    });
    connect(sessions, &SessionController::changed, this, &MainWindow::refreshState);
    connect(bus_, &WorkbenchBus::layoutProblem, this, [this](const QString& problem) {
        logWarning("Workbench",
                   LayoutStore(worker_->scenario()).defaultFile() + QStringLiteral(": ") + problem);
    });
    connect(bus_, &WorkbenchBus::playbackChanged, steering_,
            [this](bool recording) { steering_->setPlayback(recording); });
}

QDockWidget* MainWindow::addPanel(QWidget* panel, const QString& title, const QString& objectName,
                                  Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);
    dock->setWidget(panel);
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(open_);
    file->addAction(openSession_);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    file->addSeparator();
    file->addAction(recordSession_);
    file->addSeparator();
    file->addAction(storeSnapshot_);
    file->addAction(restoreSnapshot_);
    file->addAction(replayJournal_);
    QAction* exportLog = file->addAction(tr("&Export log…"));
    connect(exportLog, &QAction::triggered, logPanel_, &views::EventLogPanel::exportWithDialog);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"));
    quit->setShortcut(QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    QAction* find = edit->addAction(tr("&Find field"));
    find->setShortcut(QKeySequence::Find);
    connect(find, &QAction::triggered, this, [this] {
        treePanel_->filterEdit()->setFocus();
        treePanel_->filterEdit()->selectAll();
    });

    QMenu* simulation = menuBar()->addMenu(tr("&Simulation"));
    simulation->addAction(runHold_);
    simulation->addAction(step_);
    simulation->addSeparator();
    simulation->addActions(modes_->actions());
    simulation->addSeparator();
    for (WorkbenchFeature* feature : features_)
        simulation->addActions(feature->simulationActions());

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : findChildren<QDockWidget*>()) {
        viewMenu_->addAction(dock->toggleViewAction());
        // Plots opened later are listed after the first.
        if (dock->objectName() == QLatin1String("PlotsDock"))
            lastDockAction_ = dock->toggleViewAction();
    }
    for (WorkbenchFeature* feature : features_) viewMenu_->addActions(feature->viewActions());
    viewMenu_->addSeparator();
    QAction* saveDefault = viewMenu_->addAction(tr("&Save layout as scenario default"));
    saveDefault->setToolTip(
        tr("Write the panels, plots and bound widgets into the scenario's "
           "workbench.ini, for whoever opens it next"));
    needsScenario_ << saveDefault;
    connect(saveDefault, &QAction::triggered, this, [this] {
        QString error;
        if (saveLayoutAsScenarioDefault(&error)) {
            statusBar()->showMessage(
                tr("Layout saved in %1").arg(LayoutStore(worker_->scenario()).defaultFile()),
                kStatusMessageMs);
        } else {
            QMessageBox::warning(this, tr("Save layout"), error);
        }
    });
    QAction* resetLayout = viewMenu_->addAction(tr("Reset &layout"));
    resetLayout->setToolTip(tr("Back to the scenario's default layout, or Leme's"));
    connect(resetLayout, &QAction::triggered, this, [this] {
        if (worker_->isReady()) {
            LayoutStore(worker_->scenario()).forgetUserLayout();
            for (WorkbenchFeature* feature : features_) feature->layoutReset();
            restoreLayout();
        } else {
            restoreState(defaultLayout_);
        }
    });
    QMenu* language = viewMenu_->addMenu(tr("&Language"));
    auto* languages = new QActionGroup(this);
    const QString current = QSettings().value(QStringLiteral("language")).toString();
    const std::pair<QString, QString> choices[] = {
        {QString(), tr("System")},
        {QStringLiteral("en"), tr("English")},
        {QStringLiteral("pt_BR"), tr("Português (Brasil)")}};
    for (const auto& [code, name] : choices) {
        QAction* choice = languages->addAction(name);
        choice->setCheckable(true);
        choice->setChecked(code == current);
        connect(choice, &QAction::triggered, this, [this, code = code] { chooseLanguage(code); });
        language->addAction(choice);
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Leme"), this, [this] {
        QMessageBox::about(this, tr("About Leme"),
                           tr("<b>Leme</b> — a workbench to steer a running spacecraft "
                              "simulation by hand, after the steering facility of Hoffmann's "
                              "INPE thesis (2014)."));
    });
}

void MainWindow::createToolBar() {
    QToolBar* bar = addToolBar(tr("Simulation"));
    bar->setObjectName(QStringLiteral("SimulationToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->addAction(open_);
    bar->addSeparator();
    bar->addAction(runHold_);
    bar->addAction(step_);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr("Pace:"), this));
    bar->addActions(modes_->actions());
    bar->addWidget(factor_);
    bar->addSeparator();
    bar->addAction(storeSnapshot_);
    bar->addAction(restoreSnapshot_);
}

// ------------------------------------------------------------------------------- scenarios

void MainWindow::chooseScenario() {
    const QString start = QSettings().value(QStringLiteral("lastDirectory")).toString();
    const QString file =
        files_.fileToOpen(tr("Open scenario"), start, tr("Leme scenarios (*.leme)"));
    if (file.isEmpty()) return;
    QSettings().setValue(QStringLiteral("lastDirectory"), QFileInfo(file).absolutePath());
    openScenario(file);
}

bool MainWindow::isSessionFolder(const QString& path) {
    const QFileInfo info(path);
    return info.isDir() && QFileInfo::exists(QDir(path).filePath(QStringLiteral("session.txt")));
}

void MainWindow::openPath(const QString& path) {
    if (isSessionFolder(path)) {
        history_->sessions()->open(path);
    } else {
        openScenario(path);
    }
}

void MainWindow::chooseSession() {
    const QString start = QSettings().value(QStringLiteral("lastDirectory")).toString();
    const QString folder = files_.existingFolder(tr("Open session folder"), start);
    if (folder.isEmpty()) return;
    if (!isSessionFolder(folder)) {
        QMessageBox::warning(this, tr("Open session"),
                             tr("%1 is not a session folder (it has no session.txt).").arg(folder));
        return;
    }
    openPath(folder);
}

void MainWindow::recordSession() {
    const QString folder =
        files_.newFolder(tr("Record session into a new folder"), QStringLiteral("session"));
    if (folder.isEmpty()) return;
    bool ok = false;
    const QString title =
        QInputDialog::getText(this, tr("Record session"), tr("Title of the first node:"),
                              QLineEdit::Normal, tr("run"), &ok);
    if (!ok) return;
    history_->sessions()->record(folder, title);
}

bool MainWindow::readsAsScenario(const QString& path, QStringList& errors) {
    const std::string file = scenarioMainFile(QFileInfo(path).absoluteFilePath().toStdString());
    if (!QFileInfo(QString::fromStdString(file)).isFile()) {
        errors << tr("%1 is not a scenario: a scenario is a folder holding scenario.leme, or a "
                     ".leme file")
                      .arg(path);
        return false;
    }
    ParsedScenario parsed;
    std::vector<std::string> parseErrors;
    if (parseScenarioFile(file, parsed, parseErrors)) return true;
    for (const std::string& e : parseErrors) errors << QString::fromStdString(e);
    return false;
}

void MainWindow::showLoadErrors(const QString& path, const QStringList& errors) {
    statusBar()->showMessage(tr("Could not load %1").arg(path));
    const QString text = errors.mid(0, 30).join(QLatin1Char('\n'));
    if (errorsToStderr_) {
        std::cerr << "leme: cannot load " << path.toStdString() << "\n"
                  << text.toStdString() << '\n';
        return;
    }
    QMessageBox box(QMessageBox::Critical, tr("Open scenario"),
                    tr("The scenario %1 could not be loaded.").arg(path), QMessageBox::Ok, this);
    box.setDetailedText(errors.join(QLatin1Char('\n')));
    box.setInformativeText(text);
    box.exec();
}

void MainWindow::openScenario(const QString& path) {
    // What does not even parse (a picture, a folder without a scenario) is refused before the
    // open scenario closes: the run stays as it was.
    QStringList errors;
    if (!readsAsScenario(path, errors)) {
        showLoadErrors(path, errors);
        QTimer::singleShot(0, this, [this] { Q_EMIT scenarioLoaded(false); });
        return;
    }
    load(path);
}

void MainWindow::load(const QString& path) {
    if (worker_->isReady()) saveLayout();
    ++loadGeneration_;
    layoutPending_ = false;
    holdPainting(false);
    // A branch opens the open scenario again: what the window shows may stay where it is.
    reopening_ = worker_->isReady() && QFileInfo(path).absoluteFilePath() == worker_->scenario();
    treeModel_->detach();
    steering_->setFrames(nullptr, nullptr);
    console_->setSender(nullptr);
    for (WorkbenchFeature* feature : features_) {
        if (reopening_) {
            feature->reopening();
        } else {
            feature->closing();
        }
    }
    undo_->clear();
    logPanel_->clear();
    status_->reset();
    lastBreakpoint_.clear();
    worker_->open(QFileInfo(path).absoluteFilePath());
    setWindowTitle(tr("%1 — Leme").arg(QFileInfo(path).fileName()));
    statusBar()->showMessage(tr("Loading %1…").arg(path));
    loadProgress_->start(tr("Loading %1…").arg(QFileInfo(path).fileName()));
    refreshState();
}

void MainWindow::onLoaded(bool ok, const QStringList& errors) {
    loadProgress_->finish();
    const QString path = worker_->scenario();
    const bool reopened = std::exchange(reopening_, false);
    if (!ok) {
        if (reopened) {  // what the features kept for the scenario goes with it
            for (WorkbenchFeature* feature : features_) feature->closing();
        }
        treeModel_->clear();
        setWindowTitle(tr("Leme"));
        showLoadErrors(path, errors);
        refreshState();
        Q_EMIT scenarioLoaded(false);
        return;
    }
    // The same scenario, its rows unchanged: the docks, plots and bound widgets stay where they
    // are and show the new run. Laying the window out again and painting all of it took 20 to
    // 47 ms of each branch (leme-soak).
    auto inPlace =
        std::make_shared<bool>(reopened && treeModel_->showsRowsOf(worker_->treeStructure()));
    steering_->setFrames(&worker_->layout(), &worker_->frame());
    // The tree's rows were read on the simulation thread: the GUI thread only takes them.
    treeModel_->setStructure(worker_->treeStructure(), &worker_->layout(), steering_);
    for (WorkbenchFeature* feature : features_) feature->opened();
    onFrame(worker_->frame());  // the state at time 0 came before the tree existed
    console_->setSender(steering_);
    std::deque<std::function<void()>> steps;
    steps.push_back([this, path] {
        const views::ModelTreeStructure& rows = worker_->treeStructure();
        console_->setCompletions(rows.fieldPaths, rows.entryPointPaths);
        addRecent(path);
    });
    if (*inPlace) {
        // A step, as the layout's are: what the features post to the simulation thread (a
        // binding's adapters) comes after what the load's own answer posted (a branch's
        // restore, which would drop them).
        steps.push_back([this, inPlace] {
            for (WorkbenchFeature* feature : features_) *inPlace = feature->reopened() && *inPlace;
            if (*inPlace) return;
            layoutPending_ = true;
            holdPainting(true);
            restoreLayout();  // rare: the rows are the same, a binding is not
        });
    } else {
        // The layout (docks, plots, bound widgets) and the rest come a step a turn of the event
        // loop, with the window's painting held until the last: a load done in one go held the
        // GUI for 60 to 130 ms (leme-soak, at each branch).
        layoutPending_ = true;
        holdPainting(true);
        for (auto& step : layoutSteps()) steps.push_back(std::move(step));
    }
    const QString loaded = tr("Loaded %1: %2 fields")
                               .arg(QFileInfo(path).fileName())
                               .arg(worker_->treeStructure().fieldPaths.size());
    steps.push_back([this, loaded, inPlace] {
        layoutPending_ = false;
        holdPainting(false);
        if (!*inPlace) {
            for (WorkbenchFeature* feature : features_) feature->layoutRestored();
        }
        applySpeed();
        statusBar()->showMessage(loaded, kStatusMessageMs);
        refreshState();
        Q_EMIT scenarioLoaded(true);
    });
    runLoadSteps(std::move(steps));
}

void MainWindow::runLoadSteps(std::deque<std::function<void()>> steps) {
    if (steps.empty()) return;
    // A zero timer, not a posted call: calls posted while posted events are being sent run in
    // the same pass, before any timer.
    auto* turn = new QTimer(this);
    turn->setSingleShot(true);
    const int generation = loadGeneration_;
    connect(turn, &QTimer::timeout, this,
            [this, turn, generation, steps = std::move(steps)]() mutable {
                turn->deleteLater();
                if (generation != loadGeneration_) return;  // load() began another
                if (!worker_->isReady()) {  // closed (the window too) before the load finished
                    layoutPending_ = false;
                    holdPainting(false);
                    Q_EMIT scenarioLoaded(false);
                    return;
                }
                const std::function<void()> step = std::move(steps.front());
                steps.pop_front();
                step();
                runLoadSteps(std::move(steps));
            });
    turn->start(0);
}

void MainWindow::holdPainting(bool hold) {
    if (hold == !updatesEnabled()) return;
    setUpdatesEnabled(!hold);
    // Qt 6.4 keeps the widgets marked dirty while painting is held, and turning it on again
    // asks for a repaint only if none was: without this request nothing is painted until some
    // widget's geometry changes.
    if (!hold)
        QCoreApplication::postEvent(this, new QEvent(QEvent::UpdateRequest), Qt::LowEventPriority);
}

void MainWindow::onFrame(const views::SimulationFrame& frame) {
    treeModel_->showFrame(frame);
    status_->showFrame(frame, worker_->epoch());
    for (WorkbenchFeature* feature : features_) feature->frame(frame);
}

void MainWindow::onBreakpoint(const QString& message) {
    lastBreakpoint_ = message;
    for (WorkbenchFeature* feature : features_) feature->breakpointHit(message);
    statusBar()->showMessage(tr("Breakpoint: %1").arg(message));
}

void MainWindow::refreshState() {
    // Each action is set once, to its final state: an action set off and on again is two
    // changes, each laying the tool bar out, and this runs ten times a second.
    const bool ready = worker_->isReady();
    // A played-back node shows recorded values: running from them would not be the recorded
    // run; "Branch here" is the way back to live.
    const bool playback = history_->sessions()->mode() == SessionController::Mode::Playback;
    // A restore while recording would append frames and journal lines from an earlier time to
    // the node, which its reader then refuses: branch, or stop recording, first.
    const bool recording = history_->sessions()->mode() == SessionController::Mode::Recording;
    const auto enabledNow = [&](const QAction* action) {
        if (action == restoreSnapshot_) return ready && !playback && !recording;
        if (action == runHold_ || action == step_ || action == recordSession_ ||
            action == replayJournal_)
            return ready && !playback;
        return ready;
    };
    for (QAction* action : needsScenario_) action->setEnabled(enabledNow(action));
    const SimulatorState state = worker_->state();
    const bool running = state == SimulatorState::Executing;
    const QString runHoldText = running ? tr("&Hold") : tr("&Run");
    if (runHold_->text() != runHoldText) {
        runHold_->setText(runHoldText);
        runHold_->setIcon(QIcon::fromTheme(running ? QStringLiteral("media-playback-pause")
                                                   : QStringLiteral("media-playback-start")));
    }
    status_->showState(state, worker_->speed());
}

void MainWindow::toggleRun() {
    if (worker_->state() == SimulatorState::Executing) {
        worker_->hold();
    } else {
        worker_->run();
    }
    refreshState();
}

void MainWindow::applySpeed() {
    Speed speed;
    if (realTime_->isChecked()) {
        speed.mode = SpeedMode::RealTime;
    } else if (accelerated_->isChecked()) {
        speed.mode = SpeedMode::Accelerated;
        speed.factor = factor_->value();
    }
    factor_->setEnabled(accelerated_->isChecked());
    worker_->setSpeed(speed);
    refreshState();
}

// ------------------------------------------------------------------------------- snapshots

void MainWindow::storeSnapshot() {
    const QString file = files_.fileToSave(tr("Store snapshot"), QStringLiteral("snapshot.lsnap"),
                                           tr("Leme snapshots (*.lsnap)"));
    if (file.isEmpty()) return;
    const std::string path = file.toStdString();
    runWithProgress(
        tr("Storing snapshot…"), [path](Simulator& sim) { return storeSnapshotFile(sim, path); },
        tr("Snapshot stored in %1").arg(file));
}

void MainWindow::chooseSnapshot() {
    const QString file = files_.fileToOpen(tr("Restore snapshot"), QString(),
                                           tr("Leme snapshots (*.lsnap);;All files (*)"));
    if (!file.isEmpty()) restoreSnapshot(file);
}

void MainWindow::restoreSnapshot(const QString& file) {
    const SessionController::Mode mode = history_->sessions()->mode();
    if (mode == SessionController::Mode::Playback) {
        // Like steering: a played-back node shows its recording; "Branch here" goes live first.
        statusBar()->showMessage(
            tr("Refused: %1")
                .arg(tr("a snapshot is not restored while a recorded session plays back: use "
                        "Branch here first")),
            kStatusMessageMs);
        return;
    }
    if (mode == SessionController::Mode::Recording) {
        statusBar()->showMessage(
            tr("Refused: %1")
                .arg(tr("a snapshot is not restored while a session records: its node would "
                        "go back in time")),
            kStatusMessageMs);
        return;
    }
    const std::string path = file.toStdString();
    runWithProgress(
        tr("Restoring snapshot…"),
        [path](Simulator& sim) { return restoreSnapshotFile(sim, path); },
        tr("Snapshot restored from %1").arg(file));
}

void MainWindow::chooseJournal() {
    const QString file =
        files_.fileToOpen(tr("Replay journal"), QFileInfo(worker_->scenario()).absolutePath(),
                          tr("Leme journals (*.journal);;All files (*)"));
    if (!file.isEmpty()) replayJournal(file);
}

void MainWindow::replayJournal(const QString& path) {
    if (history_->sessions()->mode() == SessionController::Mode::Playback) {
        statusBar()->showMessage(tr("Refused: %1")
                                     .arg(tr("a journal is not replayed while a recorded session "
                                             "plays back: use Branch here first")),
                                 kStatusMessageMs);
        return;
    }
    const std::string file = path.toStdString();
    auto errors = std::make_shared<std::vector<std::string>>();
    worker_->runTask(
        [file, errors](Simulator& sim) {
            // At time 0 a journal may start at 0; later, only what is still ahead can be run.
            const Nanoseconds now = sim.simulationTime();
            std::vector<JournalEntry> entries;
            *errors =
                checkJournalFile(sim, file, now > 0 ? std::optional(now) : std::nullopt, entries);
            if (errors->empty()) sim.scheduleJournal(std::move(entries), file);
            return errors->empty() ? Result::success()
                                   : Result::failure(std::to_string(errors->size()) + " error(s)");
        },
        [this, path, errors](const Result& result) {
            if (result.ok) {
                statusBar()->showMessage(tr("Journal %1 scheduled").arg(path), kStatusMessageMs);
                return;
            }
            QStringList lines;
            for (const std::string& e : *errors) lines << QString::fromStdString(e);
            if (lines.isEmpty()) lines << QString::fromStdString(result.message);
            statusBar()->showMessage(
                tr("The journal %1 was not scheduled: %2").arg(path, lines.front()),
                kStatusMessageMs);
            if (errorsToStderr_) {
                std::cerr << lines.join(QLatin1Char('\n')).toStdString() << '\n';
                return;
            }
            QMessageBox box(
                QMessageBox::Warning, tr("Replay journal"),
                tr("The journal %1 was not scheduled; nothing of it was applied.").arg(path),
                QMessageBox::Ok, this);
            box.setInformativeText(lines.mid(0, 20).join(QLatin1Char('\n')));
            box.setDetailedText(lines.join(QLatin1Char('\n')));
            box.exec();
        });
}

void MainWindow::runWithProgress(const QString& label, std::function<Result(Simulator&)> task,
                                 const QString& doneMessage) {
    auto* progress = new DelayedProgress(this);
    progress->start(label);
    QPointer<DelayedProgress> guard(progress);
    worker_->runTask(std::move(task), [this, guard, doneMessage, label](const Result& result) {
        delete guard.data();
        if (result.ok) {
            statusBar()->showMessage(doneMessage, kStatusMessageMs);
            return;
        }
        const QString message = QString::fromStdString(result.message);
        statusBar()->showMessage(message, kStatusMessageMs);
        if (errorsToStderr_) {
            std::cerr << "leme: " << message.toStdString() << '\n';
        } else {
            QMessageBox::warning(this, tr("Leme"), message);
        }
    });
}

void MainWindow::showSteeringAnswer(const SteeringCommand& command, bool ok,
                                    const QString& message) {
    if (ok) {
        statusBar()->showMessage(message.isEmpty() ? tr("Applied") : tr("Applied: %1").arg(message),
                                 kStatusMessageMs);
        return;
    }
    statusBar()->showMessage(tr("Refused: %1").arg(message), kStatusMessageMs);
    logWarning("Steering", QStringLiteral("refused: %1 %2: %3")
                               .arg(QLatin1String(steeringActionName(command.action)),
                                    QString::fromStdString(command.argumentsText()), message));
}

void MainWindow::logWarning(const char* source, const QString& message) {
    LogEntry entry;
    entry.simulationTime = worker_->frame().simulationTime;
    entry.wallTime = std::chrono::system_clock::now();
    entry.level = LogLevel::Warning;
    entry.source = source;
    entry.message = message.toStdString();
    logPanel_->append({entry});
}

void MainWindow::offerBranchHere(const QString& reason) {
    if (errorsToStderr_ || branchOffer_) return;  // headless runs have no one to ask
    auto* box = new QMessageBox(QMessageBox::Information, tr("Steering during playback"), reason,
                                QMessageBox::Close, this);
    QPushButton* branch = box->addButton(tr("Branch here"), QMessageBox::AcceptRole);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(branch, &QPushButton::clicked, this,
            [this] { history_->sessions()->branchHere(QString()); });
    branchOffer_ = box;
    box->open();  // not modal: the run and the panels go on
}

// ------------------------------------------------------------------------------- settings

void MainWindow::addRecent(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
    if (recent.value(0) == path) return;  // opened again (a branch does): list and menu stand
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecentFiles) recent.removeLast();
    settings.setValue(QStringLiteral("recentFiles"), recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& path : recent) {
        recentMenu_->addAction(path, this, [this, path] { openScenario(path); });
    }
    recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::saveLayout() {
    // Between a load and its layout the window does not show that layout yet: the saved one
    // stands.
    if (layoutPending_) return;
    const LayoutStore store(worker_->scenario());
    store.setValue(QStringLiteral("window/state"), saveState());
    store.setValue(QStringLiteral("window/treeHeader"), treePanel_->view()->header()->saveState());
    for (WorkbenchFeature* feature : features_) feature->saveLayout(store);
}

void MainWindow::restoreLayout() {
    for (const std::function<void()>& step : layoutSteps()) step();
}

std::deque<std::function<void()>> MainWindow::layoutSteps() {
    std::deque<std::function<void()>> steps;
    // The features first: restoreState places only docks that exist (the plots it names).
    for (WorkbenchFeature* feature : features_) {
        steps.emplace_back(
            [this, feature] { feature->restoreLayout(LayoutStore(worker_->scenario())); });
    }
    steps.emplace_back([this] {
        const LayoutStore store(worker_->scenario());
        const QByteArray state = store.value(QStringLiteral("window/state")).toByteArray();
        restoreState(state.isEmpty() ? defaultLayout_ : state);
        // No saved state: the scenario's first screen as its workbench.ini writes it.
        if (state.isEmpty()) {
            for (const QString& problem : DockArrangement::read(store).apply(*this))
                logWarning("Workbench", store.defaultFile() + QStringLiteral(": ") + problem);
        }
        const QByteArray header = store.value(QStringLiteral("window/treeHeader")).toByteArray();
        if (!header.isEmpty()) treePanel_->view()->header()->restoreState(header);
    });
    return steps;
}

bool MainWindow::saveLayoutAsScenarioDefault(QString* error) {
    if (!worker_->isReady()) return false;
    saveLayout();
    return LayoutStore(worker_->scenario()).saveAsScenarioDefault(error);
}

void MainWindow::chooseLanguage(const QString& language) {
    QSettings().setValue(QStringLiteral("language"), language);
    QMessageBox::information(this, tr("Language"),
                             tr("The language changes the next time Leme starts."));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (history_->panel()->hasUnsavedNote()) {
        const auto answer = QMessageBox::question(
            this, tr("Quit Leme"), tr("The note on this session's node is not saved."),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (answer == QMessageBox::Cancel) {
            event->ignore();
            return;
        }
        if (answer == QMessageBox::Save) history_->panel()->saveNote();
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    if (worker_->isReady()) saveLayout();
    worker_->close();
    event->accept();
}

}  // namespace leme::gui
