// leme-soak (issue 21): the workbench on scenarios/baseline at AFAP for a long time, with a
// seeded scripted user doing one random thing every 0.2-1 s of wall time through the same code
// paths a user's clicks take: steering random compatible fields (the model tree's steer(), the
// console's execute(), a bound widget's change), undo and redo, docks shown and hidden, widgets
// bound and unbound, plots, snapshots stored (File > Store snapshot, its file dialog answered)
// and restored, sessions recorded (File > Record session, its dialogs answered), played back and
// branched (the history panel), hold/run/step and the pace. Every minute it prints one line:
// elapsed, simulated time, actions per kind, refusals, VmRSS and the worst lateness of a 10 ms
// GUI timer in that minute (measured all along, as tests/gui/gui_test_support.h's
// worstTimerLateness does over a shorter span). At the end a summary. Exit status 0 unless a
// crash, an exception or an assertion (a refused command or a kernel error is not a failure).
//
//   leme-soak --minutes 30 --seed 1 [--report FILE] [--with-3d] [--keep DIR]
//
// bench/soak/README.md has the command lines (offscreen, xvfb, the asan-ubsan build).

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QMetaMethod>
#include <QMetaProperty>
#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "app/gui/binding/binding_manager.h"
#include "app/gui/binding/field_binding.h"
#include "app/gui/history/history_panel.h"
#include "app/gui/history/session_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/plot_docks.h"
#include "app/gui/plots/plot_panel.h"
#include "app/gui/plots/plots_feature.h"
#include "app/gui/simulation_worker.h"
#include "app/gui/steering/steering_controller.h"
#include "kernel/field.h"
#include "kernel/literal.h"
#include "kernel/sim_time.h"
#include "kernel/simulator.h"
#include "views/console_panel.h"
#include "views/model_tree_model.h"
#include "views/model_tree_panel.h"

using namespace leme;
using namespace leme::gui;

namespace {

constexpr qint64 kProbeMs = 10;      // the GUI timer whose lateness is the stall measurement
constexpr qint64 kStallGoalMs = 50;  // test_gui_stall's goal
constexpr int kMaxBindings = 6;
constexpr int kMaxPlots = 4;
constexpr int kMaxSeriesPerPlot = 9;
constexpr int kKeepSnapshots = 6;
constexpr int kMaxForced = 12;

struct Options {
    double minutes = 30.0;
    unsigned seed = 1;
    QString report;
    QString keep;  // a folder to work in and keep (snapshots, sessions); else a temporary one
    bool with3d = false;
};

// ------------------------------------------------------------------------- measurements

long readStatusKb(const char* key) {
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly | QIODevice::Text)) return -1;
    const QByteArray wanted = QByteArray(key) + ':';
    for (const QByteArray& line : status.readAll().split('\n')) {
        if (line.startsWith(wanted))
            return line.mid(wanted.size()).trimmed().split(' ')[0].toLong();
    }
    return -1;
}

// Every event the GUI thread dispatches is timed; the slowest of each minute is named in the
// minute's line (bounded: one entry a minute). An exception escaping an event is a failure.
class SoakApplication : public QApplication {
  public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override {
        const char* cls = receiver->metaObject()->className();
        const int type = int(event->type());
        const QString name = receiver->objectName();
        QElapsedTimer clock;
        clock.start();
        bool result = false;
        try {
            result = QApplication::notify(receiver, event);
        } catch (const std::exception& e) {
            std::fprintf(stderr,
                         "soak: FAILURE: exception from an event handler (%s, event %d): %s\n", cls,
                         type, e.what());
            failed = true;
        } catch (...) {
            std::fprintf(stderr, "soak: FAILURE: unknown exception from an event handler (%s)\n",
                         cls);
            failed = true;
        }
        const qint64 ms = clock.elapsed();
        if (ms > slowestMs) {
            slowestMs = ms;
            slowest = QStringLiteral("%1%2 event %3")
                          .arg(QLatin1String(cls),
                               name.isEmpty() ? QString() : QStringLiteral(" \"%1\"").arg(name))
                          .arg(type);
        }
        if (ms >= 1000)
            std::fprintf(stderr, "soak: a GUI event took %lld ms: %s%s event %d\n",
                         static_cast<long long>(ms), cls,
                         name.isEmpty() ? "" : qPrintable(QStringLiteral(" \"%1\"").arg(name)),
                         type);
        return result;
    }
    qint64 slowestMs = 0;  // this minute's slowest event (an event holding a dialog's loop too)
    QString slowest;
    bool failed = false;
};

int qtWarnings = 0;
std::set<std::string> warningTexts;
void messageHandler(QtMsgType type, const QMessageLogContext&, const QString& message) {
    if (type == QtDebugMsg || type == QtInfoMsg) return;
    ++qtWarnings;
    const std::string text = message.toStdString();
    // Each distinct text once (bounded), so a repeated warning cannot grow the soak itself.
    if (warningTexts.size() < 50 && warningTexts.insert(text).second)
        std::fprintf(stderr, "soak: qt %s: %s\n", type == QtWarningMsg ? "warning" : "critical",
                     text.c_str());
    if (type == QtFatalMsg) std::abort();
}

// ------------------------------------------------------------------------- the scripted user

class Soak : public QObject {
  public:
    Soak(MainWindow& window, const Options& options, const QString& workDir,
         const QString& scenario)
        : window_(window),
          options_(options),
          work_(workDir),
          scenario_(scenario),
          rng_(options.seed) {}

    void start();
    bool finished() const { return finished_; }
    int exitCode() const { return exitCode_; }

  private:
    using Action = void (Soak::*)();
    struct Kind {
        const char* name;
        int weight;
        Action act;
    };

    // Random helpers.
    double uniform(double a, double b) {
        return std::uniform_real_distribution<double>(a, b)(rng_);
    }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }
    template <class T>
    const T& any(const std::vector<T>& v) {
        return v[std::size_t(pick(int(v.size())))];
    }

    void count(const char* kind, const char* outcome = "done") {
        ++minuteActions_[std::string(kind) +
                         (std::string(outcome) == "done" ? "" : ":" + std::string(outcome))];
        ++totalActions_[std::string(kind) +
                        (std::string(outcome) == "done" ? "" : ":" + std::string(outcome))];
    }

    void scheduleNext();
    void act();
    void keepRunning();
    void probe();
    void sampleMemory();
    void minuteLine();
    void finish();
    void print(const QString& line);
    void collectFields();

    // The actions.
    void steerTree();
    void steerConsole();
    void undoRedo();
    void toggleDock();
    void bindWidget();
    void nudgeWidget();
    void plotField();
    void storeSnapshot();
    void restoreSnapshot();
    void recordSession();
    void playBack();
    void branch();
    void runHold();
    void pace();

    // A steering command's words for a random steerable field: action, target, value.
    bool randomCommand(QString& action, QString& target, QString& value);
    QString randomValue(const Field& field, const QString& current, std::optional<int> element);
    // Answers the dialogs an action opens (file, input), and closes any other modal box.
    void answerDialogs();
    QAction* actionByText(const QString& text) const;
    bool inPlayback() const {
        return window_.sessions()->mode() == SessionController::Mode::Playback;
    }

    MainWindow& window_;
    Options options_;
    QString work_;
    QString scenario_;
    std::mt19937 rng_;
    std::vector<const Field*> steerable_;
    std::vector<const Field*> plottable_;
    std::vector<const Field*> bindable_;
    std::set<QString> forced_;
    std::vector<QString> snapshots_;
    std::vector<QString> sessions_;
    int snapshotSerial_ = 0;
    int sessionSerial_ = 0;

    // What the dialogs of the action under way are answered with.
    QString dialogPath_;
    QString dialogText_;
    int dialogChecks_ = 0;
    qint64 modalSinceMs_ = -1;

    QElapsedTimer wall_;
    QElapsedTimer probeClock_;
    QTimer probeTimer_;
    QTimer memoryTimer_;
    QTimer minuteTimer_;
    QTimer dialogTimer_;
    qint64 expected_ = kProbeMs;
    qint64 minuteWorst_ = 0;
    QString minuteWorstAfter_;
    qint64 worst_ = 0;
    QString worstAfter_;
    double worstAtMinute_ = 0;
    QString lastAction_ = QStringLiteral("start");
    long peakRss_ = 0;
    long rssMinute2_ = -1;
    long lastRss_ = 0;
    int minute_ = 0;
    int minutesOverGoal_ = 0;
    int frames_ = 0;
    int loads_ = 0;
    int refusedSteers_ = 0;
    int refusedInPlayback_ = 0;
    int appliedSteers_ = 0;
    int sessionFailures_ = 0;
    int unexpectedDialogs_ = 0;
    std::map<std::string, int> minuteActions_;
    std::map<std::string, int> totalActions_;
    qint64 resumeAtMs_ = -1;  // held or slowed by the script: back to AFAP then
    qint64 playbackSinceMs_ = -1;
    bool paceChanged_ = false;
    bool finished_ = false;
    int exitCode_ = 0;
    const bool trace_ = qEnvironmentVariableIsSet("LEME_SOAK_TRACE");  // each action on stderr
    QFile report_;
};

void Soak::print(const QString& line) {
    std::printf("%s\n", qPrintable(line));
    std::fflush(stdout);
    if (report_.isOpen()) {
        report_.write(line.toUtf8() + '\n');
        report_.flush();
    }
}

void Soak::collectFields() {
    steerable_.clear();
    plottable_.clear();
    bindable_.clear();
    const Simulator* sim = window_.worker()->simulator();
    if (!sim) return;
    const auto* factory = &window_.bindings()->factory();
    for (const Field* f : sim->fields()) {
        if (f->type() == FieldType::String) continue;  // device names and script paths
        steerable_.push_back(f);
        if (f->count() <= 16) plottable_.push_back(f);
        if (!factory->typesFor(binding::describeField(*f)).isEmpty()) bindable_.push_back(f);
    }
}

void Soak::start() {
    if (!options_.report.isEmpty()) {
        report_.setFileName(options_.report);
        if (!report_.open(QIODevice::WriteOnly | QIODevice::Text | QIODevice::Truncate))
            std::fprintf(stderr, "soak: cannot write %s\n", qPrintable(options_.report));
    }
    collectFields();
    print(QStringLiteral("soak: %1 on %2, seed %3, %4 min, %5 steerable fields, %6 bindable, work "
                         "folder %7%8")
              .arg(QGuiApplication::platformName(), scenario_)
              .arg(options_.seed)
              .arg(options_.minutes)
              .arg(steerable_.size())
              .arg(bindable_.size())
              .arg(work_, options_.with3d ? QStringLiteral(", 3D docks included") : QString()));

    SteeringController* steering = window_.steering();
    connect(steering, &SteeringController::answered, this,
            [this](const SteeringCommand&, bool ok, const QString&) {
                if (ok) {
                    ++appliedSteers_;
                } else {
                    ++refusedSteers_;
                }
            });
    connect(steering, &SteeringController::refusedInPlayback, this,
            [this] { ++refusedInPlayback_; });
    connect(window_.sessions(), &SessionController::failed, this, [this](const QString& message) {
        ++sessionFailures_;
        if (sessionFailures_ <= 20)
            std::fprintf(stderr, "soak: session refused: %s\n", qPrintable(message));
    });
    connect(window_.worker(), &SimulationWorker::frameReady, this, [this] { ++frames_; });
    connect(&window_, &MainWindow::scenarioLoaded, this, [this](bool ok) {
        ++loads_;
        if (ok) collectFields();
        forced_.clear();  // a reload starts from the scenario's values
    });

    wall_.start();
    probeClock_.start();
    probeTimer_.setTimerType(Qt::PreciseTimer);
    probeTimer_.setInterval(int(kProbeMs));
    connect(&probeTimer_, &QTimer::timeout, this, &Soak::probe);
    probeTimer_.start();
    memoryTimer_.setInterval(1000);
    connect(&memoryTimer_, &QTimer::timeout, this, &Soak::sampleMemory);
    memoryTimer_.start();
    minuteTimer_.setInterval(60000);
    connect(&minuteTimer_, &QTimer::timeout, this, &Soak::minuteLine);
    minuteTimer_.start();
    // Modal dialogs run their own loop: this timer answers them from inside it.
    dialogTimer_.setInterval(50);
    connect(&dialogTimer_, &QTimer::timeout, this, &Soak::answerDialogs);
    dialogTimer_.start();
    static_cast<SoakApplication*>(QCoreApplication::instance())->slowestMs = 0;
    sampleMemory();
    scheduleNext();
}

void Soak::probe() {
    const qint64 now = probeClock_.elapsed();
    const qint64 late = now - expected_;
    if (late >= 1000)
        std::fprintf(stderr, "soak: %.1f s: the GUI timer fired %lld ms late (after %s)\n",
                     double(wall_.elapsed()) / 1000.0, static_cast<long long>(late),
                     qPrintable(lastAction_));
    if (late > minuteWorst_) {
        minuteWorst_ = late;
        minuteWorstAfter_ = lastAction_;
    }
    expected_ = now + kProbeMs;
}

void Soak::sampleMemory() {
    lastRss_ = readStatusKb("VmRSS");
    peakRss_ = std::max(peakRss_, lastRss_);
}

void Soak::scheduleNext() {
    if (finished_) return;
    const int delay = std::uniform_int_distribution<int>(200, 1000)(rng_);
    QTimer::singleShot(delay, this, &Soak::act);
}

// What the script puts back by itself: a hold or a slower pace lasts a few seconds, a playback
// ends in a branch (or, when that fails, the scenario opened again).
void Soak::keepRunning() {
    const qint64 now = wall_.elapsed();
    SimulationWorker* worker = window_.worker();
    if (!worker->isReady()) return;
    if (inPlayback()) {
        if (playbackSinceMs_ < 0) playbackSinceMs_ = now;
        if (now - playbackSinceMs_ > 20000) {
            // Stuck in playback (every branch refused): File > Open recent, the scenario again.
            count("reopen");
            lastAction_ = QStringLiteral("reopen");
            playbackSinceMs_ = -1;
            window_.openScenario(scenario_);
        }
        return;
    }
    playbackSinceMs_ = -1;
    if (resumeAtMs_ >= 0 && now >= resumeAtMs_) {
        resumeAtMs_ = -1;
        if (paceChanged_) {
            if (QAction* afap = actionByText(QStringLiteral("As fast as possible")))
                afap->trigger();
            paceChanged_ = false;
            count("pace", "afap");
        }
        if (worker->state() != SimulatorState::Executing && window_.runHoldAction()->isEnabled()) {
            window_.runHoldAction()->trigger();
            count("run/hold", "run");
        }
    }
}

void Soak::act() {
    if (finished_) return;
    if (wall_.elapsed() >= qint64(options_.minutes * 60000.0)) {
        finish();
        return;
    }
    keepRunning();
    if (!window_.worker()->isReady()) {  // a branch or a reopen loading
        scheduleNext();
        return;
    }
    static const Kind kinds[] = {
        {"steer", 30, &Soak::steerTree},        {"console", 8, &Soak::steerConsole},
        {"undo", 8, &Soak::undoRedo},           {"dock", 10, &Soak::toggleDock},
        {"bind", 4, &Soak::bindWidget},         {"widget", 6, &Soak::nudgeWidget},
        {"plot", 5, &Soak::plotField},          {"store", 4, &Soak::storeSnapshot},
        {"restore", 3, &Soak::restoreSnapshot}, {"record", 2, &Soak::recordSession},
        {"playback", 3, &Soak::playBack},       {"branch", 3, &Soak::branch},
        {"run/hold", 3, &Soak::runHold},        {"pace", 2, &Soak::pace},
    };
    int total = 0;
    for (const Kind& k : kinds) total += k.weight;
    int r = pick(total);
    for (const Kind& k : kinds) {
        if (r < k.weight) {
            lastAction_ = QLatin1String(k.name);
            if (trace_)
                std::fprintf(stderr, "soak: %.1f s: %s\n", double(wall_.elapsed()) / 1000.0,
                             k.name);
            (this->*k.act)();
            if (trace_)
                std::fprintf(stderr, "soak: %.1f s: %s returned\n",
                             double(wall_.elapsed()) / 1000.0, k.name);
            break;
        }
        r -= k.weight;
    }
    scheduleNext();
}

// ------------------------------------------------------------------------- steering

QString Soak::randomValue(const Field& field, const QString& current, std::optional<int> element) {
    const FieldMeta& meta = field.meta();
    const bool bounded = std::isfinite(meta.min) && std::isfinite(meta.max);
    auto number = [&](double now) {
        if (!std::isfinite(now)) now = 0.0;
        double v = 0.0;
        if (bounded && chance(0.7)) {
            // Across the range (log-uniform when it spans decades above zero).
            if (meta.min > 0 && meta.max / meta.min > 1e3) {
                v = std::exp(uniform(std::log(meta.min), std::log(meta.max)));
            } else {
                v = uniform(meta.min, meta.max);
            }
        } else {
            // Near the present value, as a user nudges it.
            const double scale = std::abs(now) > 1e-9 ? std::abs(now) : 1.0;
            v = now + std::normal_distribution<double>(0.0, 0.1)(rng_) * scale;
        }
        if (chance(0.03)) v = meta.min > -1e300 ? meta.min : (meta.max < 1e300 ? meta.max : v);
        return std::clamp(v, meta.min, meta.max);
    };
    std::vector<double> now;
    if (auto literal = parseLiteral(current.toStdString())) {
        for (const std::string& item : literal->items) {
            bool ok = false;
            const double d = QString::fromStdString(item).toDouble(&ok);
            now.push_back(ok ? d : 0.0);
        }
    }
    auto nowAt = [&](std::size_t i) { return i < now.size() ? now[i] : 0.0; };
    switch (field.type()) {
        case FieldType::Bool:
            return chance(0.5) ? QStringLiteral("true") : QStringLiteral("false");
        case FieldType::Int32:
        case FieldType::Int64: {
            const double lo = std::isfinite(meta.min) ? meta.min : nowAt(0) - 5;
            const double hi = std::isfinite(meta.max) ? meta.max : nowAt(0) + 5;
            double v = (hi - lo) < 1e6 ? std::round(uniform(lo, hi))
                                       : std::round(nowAt(0) + uniform(-5, 5));
            v = std::clamp(v, std::max(lo, -2e9), std::min(hi, 2e9));
            return QString::number(qint64(v));
        }
        case FieldType::Enum: {
            if (meta.enumNames.empty()) return QStringLiteral("0");
            return QString::fromStdString(any(meta.enumNames));
        }
        case FieldType::Double:
            return QString::fromStdString(formatDouble(number(nowAt(0))));
        case FieldType::Quaternion: {
            std::normal_distribution<double> n(0.0, 1.0);
            double q[4] = {n(rng_), n(rng_), n(rng_), n(rng_)};
            const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            QStringList items;
            for (double c : q) items << QString::fromStdString(formatDouble(c / norm));
            return QLatin1Char('[') + items.join(QLatin1Char(',')) + QLatin1Char(']');
        }
        case FieldType::Vector3:
        case FieldType::DoubleArray: {
            if (element)
                return QString::fromStdString(formatDouble(number(nowAt(std::size_t(*element)))));
            QStringList items;
            for (std::size_t i = 0; i < field.count(); ++i)
                items << QString::fromStdString(formatDouble(number(nowAt(i))));
            return QLatin1Char('[') + items.join(QLatin1Char(',')) + QLatin1Char(']');
        }
        case FieldType::String:
            break;
    }
    return {};
}

bool Soak::randomCommand(QString& action, QString& target, QString& value) {
    if (steerable_.empty()) return false;
    views::ModelTreeModel* tree = window_.treeModel();
    // Unforce what the script forced, now and then, and always when much is forced.
    if (!forced_.empty() && (forced_.size() > kMaxForced || chance(0.2))) {
        auto it = forced_.begin();
        std::advance(it, pick(int(forced_.size())));
        action = QStringLiteral("unforce");
        target = *it;
        forced_.erase(it);
        return true;
    }
    const Field& field = *any(steerable_);
    target = QString::fromStdString(field.path());
    std::optional<int> element;
    const bool elementwise =
        field.type() == FieldType::Vector3 || field.type() == FieldType::DoubleArray;
    if (elementwise && chance(0.4)) {
        element = pick(int(field.count()));
        target += QStringLiteral("[%1]").arg(*element);
    }
    const QModelIndex row = tree->indexOfPath(QString::fromStdString(field.path()));
    const QString current = row.isValid() ? tree->valueTextOf(row) : QString();
    value = randomValue(field, current, element);
    // Inputs and parameters are set or forced; an output only forced (a set is overwritten at
    // its next computation, and thesis Fig 5.9's forcing of an output is what is interesting).
    const bool force = field.meta().kind == FieldKind::Output ? chance(0.6) : chance(0.25);
    action = force ? QStringLiteral("force") : QStringLiteral("set");
    if (force) forced_.insert(target);
    return true;
}

// The model tree: the edit of a value cell (setData) or the context menu's Set/Force/Unforce,
// all of which end in ModelTreeModel::steer and the one steering path.
void Soak::steerTree() {
    QString action, target, value;
    if (!randomCommand(action, target, value)) return count("steer", "none");
    views::ModelTreeModel* tree = window_.treeModel();
    QModelIndex row = tree->indexOfPath(target);
    if (!row.isValid()) return count("steer", "no-row");
    if (action == QLatin1String("set") && chance(0.5)) {
        // Typed into the value cell.
        tree->setData(row.siblingAtColumn(views::ModelTreeModel::ValueColumn), value, Qt::EditRole);
    } else {
        const SteeringAction a = action == QLatin1String("set")     ? SteeringAction::Set
                                 : action == QLatin1String("force") ? SteeringAction::Force
                                                                    : SteeringAction::Unforce;
        tree->steer(row, a, value);
    }
    count("steer", action.toLatin1().constData());
}

// The console: a journal command typed and entered.
void Soak::steerConsole() {
    QString action, target, value;
    if (!randomCommand(action, target, value)) return count("console", "none");
    window_.console()->execute(action + QLatin1Char(' ') + target +
                               (value.isEmpty() ? QString() : QLatin1Char(' ') + value));
    count("console", action.toLatin1().constData());
}

// Edit > Undo / Redo.
void Soak::undoRedo() {
    QUndoStack* undo = window_.undoStack();
    if (chance(0.7) && undo->canUndo()) {
        undo->undo();
        count("undo", "undo");
    } else if (undo->canRedo()) {
        undo->redo();
        count("undo", "redo");
    } else {
        count("undo", "nothing");
    }
}

// ------------------------------------------------------------------------- docks, widgets, plots

// View > (a dock): shown or hidden through its toggle action, as the View menu does.
void Soak::toggleDock() {
    std::vector<QDockWidget*> docks;
    for (QDockWidget* dock : window_.findChildren<QDockWidget*>()) {
        const QString name = dock->objectName();
        if (name.startsWith(QLatin1String("BindingDock"))) continue;  // unbinding is bindWidget's
        if (!options_.with3d &&
            (name == QLatin1String("AttitudeDock") || name == QLatin1String("OrbitDock")))
            continue;  // Qt 3D renders in software on the GUI thread: --with-3d
        docks.push_back(dock);
    }
    if (docks.empty()) return count("dock", "none");
    QDockWidget* dock = any(docks);
    const bool wasVisible = dock->isVisible();
    dock->toggleViewAction()->trigger();
    if (!wasVisible) dock->raise();
    count("dock", wasVisible ? "hide" : "show");
}

// Simulation > Bind widget… (the linkage dialog's OK: BindingManager::bind with its spec), or a
// bound widget's dock closed (which unbinds it).
void Soak::bindWidget() {
    binding::BindingManager* manager = window_.bindings();
    const auto& bindings = manager->bindings();
    if (!bindings.empty() && (int(bindings.size()) >= kMaxBindings || chance(0.4))) {
        const binding::FieldBinding* b = any(bindings);
        if (QDockWidget* dock = manager->dockOf(b)) {
            dock->close();  // WA_DeleteOnClose: the binding goes with its dock
            return count("bind", "unbind");
        }
        return count("bind", "no-dock");
    }
    if (bindable_.empty()) return count("bind", "none");
    const Field& field = *any(bindable_);
    const QStringList types = manager->factory().typesFor(binding::describeField(field));
    binding::BindingSpec spec;
    spec.fieldPath = QString::fromStdString(field.path());
    spec.widgetType = types[pick(int(types.size()))];
    spec.force = chance(0.3);
    QString reason;
    if (manager->bind(spec, &reason)) {
        count("bind", "bind");
    } else {
        count("bind", "refused");
    }
}

// A bound widget changed by its user: the new value written and its change signal emitted, as a
// widget does for a user's change (widgets/steering_value.h), then editingFinished.
void Soak::nudgeWidget() {
    const auto& bindings = window_.bindings()->bindings();
    if (bindings.empty()) return bindWidget();
    QWidget* widget = any(bindings)->widget();
    if (!widget) return count("widget", "none");
    const QMetaObject* meta = widget->metaObject();
    const QMetaProperty property = meta->userProperty();
    if (!property.isValid() || !property.hasNotifySignal()) return count("widget", "no-property");
    QList<double> value = property.read(widget).value<QList<double>>();
    for (double& v : value) {
        const double scale = std::abs(v) > 1e-9 ? std::abs(v) : 1.0;
        v += std::normal_distribution<double>(0.0, 0.05)(rng_) * scale;
    }
    property.write(widget, QVariant::fromValue(value));
    const QList<double> shown = property.read(widget).value<QList<double>>();
    const QMetaMethod notify = property.notifySignal();
    if (notify.parameterCount() == 1) {
        notify.invoke(widget, Qt::DirectConnection, Q_ARG(QList<double>, shown));
    } else {
        notify.invoke(widget, Qt::DirectConnection);
    }
    const int finished = meta->indexOfSignal("editingFinished()");
    if (finished >= 0) meta->method(finished).invoke(widget, Qt::DirectConnection);
    count("widget", "changed");
}

// The model tree's "Plot" (into the current plot), View > New plot, a plot's Clear.
void Soak::plotField() {
    auto* plots = window_.feature<plots::PlotsFeature>();
    if (!plots || plottable_.empty()) return count("plot", "none");
    plots::PlotDocks* docks = plots->docks();
    if (int(docks->plots().size()) < kMaxPlots && chance(0.1)) {
        docks->newPlotAction()->trigger();
        return count("plot", "new");
    }
    plots::PlotPanel* current = docks->current();
    if (current && (current->seriesCount() > kMaxSeriesPerPlot || chance(0.1))) {
        current->clearSeries();
        return count("plot", "clear");
    }
    const Field& field = *any(plottable_);
    Q_EMIT window_.treePanel()->plotRequested(QString::fromStdString(field.path()));
    count("plot", "field");
}

// ------------------------------------------------------------------------- snapshots, sessions

QAction* Soak::actionByText(const QString& text) const {
    for (QAction* a : window_.findChildren<QAction*>()) {
        if (a->text() == text) return a;
    }
    return nullptr;
}

void Soak::answerDialogs() {
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal || !modal->isVisible()) {
        modalSinceMs_ = -1;
        return;
    }
    if (modalSinceMs_ < 0) modalSinceMs_ = wall_.elapsed();
    if (wall_.elapsed() - modalSinceMs_ > 10000 && !qobject_cast<QProgressDialog*>(modal)) {
        // Not answered in 10 s: a dialog this script does not know; closed so the run goes on.
        std::fprintf(stderr, "soak: the modal %s (%s) stayed 10 s: closed\n",
                     modal->metaObject()->className(), qPrintable(modal->windowTitle()));
        ++unexpectedDialogs_;
        modalSinceMs_ = -1;
        modal->close();
        return;
    }
    if (trace_)
        std::fprintf(stderr, "soak: modal %s (%s)\n", modal->metaObject()->className(),
                     qPrintable(modal->windowTitle()));
    if (qobject_cast<QProgressDialog*>(modal)) return;  // the window's own progress: it goes
    if (auto* files = qobject_cast<QFileDialog*>(modal)) {
        if (dialogPath_.isEmpty()) {
            files->reject();
            ++unexpectedDialogs_;
            return;
        }
        // The answer is typed into the name box until the dialog shows it, then accepted from
        // an event of its own (an overwrite question in accept() would wait for this timer,
        // which is busy here).
        if (files->selectedFiles().value(0) != dialogPath_) {
            if (trace_)
                std::fprintf(stderr, "soak: file dialog shows %s\n",
                             qPrintable(files->selectedFiles().join(QLatin1Char('|'))));
            // Typed into the name box (selectFile leaves a focused box as it is).
            if (auto* name = files->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))) {
                name->setText(dialogPath_);
            } else {
                files->selectFile(dialogPath_);
            }
            return;
        }
        if (++dialogChecks_ < 3) return;  // the same answer shown for a few ticks: settled
        dialogChecks_ = 0;
        dialogPath_.clear();
        QPointer<QFileDialog> dialog(files);
        QTimer::singleShot(0, files, [dialog] {
            // QFileDialog::accept is protected, QDialog's is not.
            if (dialog) static_cast<QDialog*>(dialog.data())->accept();
        });
        return;
    }
    if (auto* input = qobject_cast<QInputDialog*>(modal)) {
        input->setTextValue(dialogText_);
        QPointer<QInputDialog> dialog(input);
        QTimer::singleShot(0, input, [dialog] {
            if (dialog) dialog->accept();
        });
        return;
    }
    // Anything else (a message box nobody expected) is noted and closed.
    ++unexpectedDialogs_;
    if (auto* box = qobject_cast<QMessageBox*>(modal)) {
        std::fprintf(stderr, "soak: unexpected message box: %s: %s\n",
                     qPrintable(box->windowTitle()), qPrintable(box->text()));
        if (QAbstractButton* yes = box->button(QMessageBox::Yes)) {
            yes->click();
        } else {
            box->reject();
        }
        return;
    }
    std::fprintf(stderr, "soak: unexpected modal %s, closed\n", modal->metaObject()->className());
    modal->close();
}

// File > Store snapshot…: the action, its file dialog answered with a new file.
void Soak::storeSnapshot() {
    QAction* store = actionByText(QStringLiteral("&Store snapshot…"));
    if (!store || !store->isEnabled()) return count("store", "disabled");
    const QString file = QDir(work_).filePath(
        QStringLiteral("soak-%1.lsnap").arg(++snapshotSerial_, 5, 10, QLatin1Char('0')));
    dialogPath_ = file;
    store->trigger();  // the dialog's loop runs here; answerDialogs() answers it
    dialogPath_.clear();
    snapshots_.push_back(file);
    while (int(snapshots_.size()) > kKeepSnapshots) {
        QFile::remove(snapshots_.front());
        snapshots_.erase(snapshots_.begin());
    }
    count("store");
}

// File > Restore snapshot…: MainWindow::restoreSnapshot, what the dialog's choice is given to.
void Soak::restoreSnapshot() {
    if (snapshots_.empty()) return count("restore", "none");
    // Not the oldest kept: storeSnapshot may remove that one while the restore is queued.
    const int newest = std::min(int(snapshots_.size()), kKeepSnapshots - 2);
    const QString file = snapshots_[snapshots_.size() - 1 - std::size_t(pick(newest))];
    if (!QFileInfo::exists(file)) return count("restore", "not-yet");  // the store's task queued
    window_.restoreSnapshot(file);
    count("restore");
}

// File > Record session…: the action, its folder dialog and title dialog answered.
void Soak::recordSession() {
    QAction* record = actionByText(QStringLiteral("Record s&ession…"));
    if (!record || !record->isEnabled()) return count("record", "disabled");
    // The sessions that are no longer open go (a soak at AFAP records a lot).
    const QString open = window_.sessions()->directory();
    for (auto it = sessions_.begin(); it != sessions_.end();) {
        if (QDir(*it).absolutePath() != open) {
            QDir(*it).removeRecursively();
            it = sessions_.erase(it);
        } else {
            ++it;
        }
    }
    const QString folder = QDir(work_).filePath(QStringLiteral("session-%1").arg(++sessionSerial_));
    dialogPath_ = folder;
    dialogText_ = QStringLiteral("soak %1").arg(sessionSerial_);
    record->trigger();
    dialogPath_.clear();
    sessions_.push_back(folder);
    count("record");
}

// The history panel: a node selected in its tree (plays it back), then the horizon slider moved,
// or play/pause.
void Soak::playBack() {
    SessionController* sessions = window_.sessions();
    HistoryPanel* panel = window_.historyPanel();
    if (!sessions->isOpen() || sessions->nodes().empty()) return count("playback", "no-session");
    if (inPlayback()) {
        if (chance(0.5)) {
            const int max = panel->horizonSlider()->maximum();
            panel->horizonSlider()->setValue(pick(max + 1));
            return count("playback", "seek");
        }
        if (sessions->isPlaying()) {
            sessions->setPlaying(false);
            return count("playback", "pause");
        }
        sessions->setFactor(chance(0.8) ? uniform(1.0, 100.0) : -uniform(1.0, 100.0));
        sessions->setPlaying(true);
        return count("playback", "play");
    }
    QTreeWidget* tree = panel->tree();
    std::vector<QTreeWidgetItem*> items;
    for (QTreeWidgetItemIterator it(tree); *it; ++it) items.push_back(*it);
    if (items.empty()) return count("playback", "no-node");
    QTreeWidgetItem* item = any(items);
    tree->clearSelection();
    item->setSelected(true);  // itemSelectionChanged: the panel selects the node
    count("playback", "select");
}

// The history panel's "Branch here" (a child of the played node at the playback time).
void Soak::branch() {
    if (!inPlayback()) return playBack();
    QPushButton* button = window_.historyPanel()->branchButton();
    if (!button->isEnabled()) return count("branch", "disabled");
    button->click();
    count("branch");
}

// ------------------------------------------------------------------------- run, hold, pace

void Soak::runHold() {
    QAction* runHold = window_.runHoldAction();
    if (!runHold->isEnabled()) return count("run/hold", "disabled");
    const bool running = window_.worker()->state() == SimulatorState::Executing;
    if (!running && chance(0.3) && window_.stepAction()->isEnabled()) {
        window_.stepAction()->trigger();
        resumeAtMs_ = wall_.elapsed() + 2000;
        return count("run/hold", "step");
    }
    runHold->trigger();
    if (running)
        resumeAtMs_ = wall_.elapsed() + std::uniform_int_distribution<int>(1000, 5000)(rng_);
    count("run/hold", running ? "hold" : "run");
}

// The toolbar's pace: real time or accelerated (its factor spin box) for a few seconds.
void Soak::pace() {
    const bool realTime = chance(0.4);
    QAction* mode =
        actionByText(realTime ? QStringLiteral("Real time") : QStringLiteral("Accelerated"));
    if (!mode) return count("pace", "none");
    mode->trigger();
    if (!realTime) {
        for (QDoubleSpinBox* box : window_.findChildren<QDoubleSpinBox*>()) {
            if (box->toolTip().startsWith(QLatin1String("Acceleration factor"))) {
                box->setValue(std::exp(uniform(std::log(1.0), std::log(1000.0))));
                break;
            }
        }
    }
    paceChanged_ = true;
    resumeAtMs_ = wall_.elapsed() + std::uniform_int_distribution<int>(2000, 6000)(rng_);
    count("pace", realTime ? "realtime" : "accelerated");
}

// ------------------------------------------------------------------------- reports

QString actionsText(const std::map<std::string, int>& actions) {
    // "steer 40 (set 20, force 12, unforce 8)": the kinds, with their outcomes.
    std::map<std::string, std::map<std::string, int>> byKind;
    for (const auto& [key, n] : actions) {
        const auto colon = key.find(':');
        byKind[key.substr(0, colon)][colon == std::string::npos ? "" : key.substr(colon + 1)] += n;
    }
    QStringList parts;
    for (const auto& [kind, outcomes] : byKind) {
        int total = 0;
        QStringList detail;
        for (const auto& [outcome, n] : outcomes) {
            total += n;
            if (!outcome.empty())
                detail << QStringLiteral("%1 %2").arg(QString::fromStdString(outcome)).arg(n);
        }
        parts << QStringLiteral("%1 %2%3")
                     .arg(QString::fromStdString(kind))
                     .arg(total)
                     .arg(detail.isEmpty()
                              ? QString()
                              : QStringLiteral(" (") + detail.join(QStringLiteral(", ")) +
                                    QLatin1Char(')'));
    }
    return parts.join(QStringLiteral("; "));
}

void Soak::minuteLine() {
    ++minute_;
    sampleMemory();
    if (minute_ == 2) rssMinute2_ = lastRss_;
    auto* app = static_cast<SoakApplication*>(QCoreApplication::instance());
    if (minuteWorst_ > worst_) {
        worst_ = minuteWorst_;
        worstAfter_ = minuteWorstAfter_;
        worstAtMinute_ = minute_;
    }
    if (minuteWorst_ >= kStallGoalMs) ++minutesOverGoal_;
    const views::SimulationFrame& frame = window_.worker()->frame();
    print(QStringLiteral("minute %1: wall %2 s, sim %3 s, %4 frames, mode %5; actions: %6; "
                         "steering %7 applied, %8 refused (%9 in playback), session refusals %10, "
                         "loads %11; VmRSS %12 MB; worst lateness %13 ms (after %14; slowest event "
                         "%15 ms, %16); qt warnings %17")
              .arg(minute_)
              .arg(double(wall_.elapsed()) / 1000.0, 0, 'f', 1)
              .arg(QString::fromStdString(formatSeconds(frame.simulationTime)))
              .arg(frames_)
              .arg(inPlayback() ? QStringLiteral("playback")
                   : window_.worker()->state() == SimulatorState::Executing
                       ? QStringLiteral("running")
                       : QStringLiteral("held"))
              .arg(actionsText(minuteActions_))
              .arg(appliedSteers_)
              .arg(refusedSteers_)
              .arg(refusedInPlayback_)
              .arg(sessionFailures_)
              .arg(loads_)
              .arg(double(lastRss_) / 1024.0, 0, 'f', 1)
              .arg(minuteWorst_)
              .arg(minuteWorstAfter_)
              .arg(app->slowestMs)
              .arg(app->slowest)
              .arg(qtWarnings));
    minuteActions_.clear();
    frames_ = 0;
    minuteWorst_ = 0;
    app->slowestMs = 0;
    app->slowest.clear();
}

void Soak::finish() {
    finished_ = true;
    // The part-minute since the last line counts for the worst.
    if (minuteWorst_ > worst_) {
        worst_ = minuteWorst_;
        worstAfter_ = minuteWorstAfter_;
        worstAtMinute_ = minute_ + 1;
    }
    probeTimer_.stop();
    minuteTimer_.stop();
    sampleMemory();
    const long hwm = readStatusKb("VmHWM");
    auto* app = static_cast<SoakApplication*>(QCoreApplication::instance());
    const bool failed = app->failed;
    exitCode_ = failed ? 1 : 0;
    const long growth = rssMinute2_ >= 0 ? lastRss_ - rssMinute2_ : -1;
    print(QStringLiteral("summary: %1 min wall, seed %2, sim %3 s; actions: %4")
              .arg(double(wall_.elapsed()) / 60000.0, 0, 'f', 2)
              .arg(options_.seed)
              .arg(QString::fromStdString(formatSeconds(window_.worker()->frame().simulationTime)))
              .arg(actionsText(totalActions_)));
    print(QStringLiteral("summary: steering %1 applied, %2 refused (%3 in playback); session "
                         "refusals %4; scenario loads %5; unexpected dialogs %6; qt warnings %7")
              .arg(appliedSteers_)
              .arg(refusedSteers_)
              .arg(refusedInPlayback_)
              .arg(sessionFailures_)
              .arg(loads_)
              .arg(unexpectedDialogs_)
              .arg(qtWarnings));
    print(QStringLiteral("summary: peak VmRSS %1 MB (VmHWM %2 MB), VmRSS at minute 2 %3 MB, at the "
                         "end %4 MB, growth from minute 2 %5")
              .arg(double(peakRss_) / 1024.0, 0, 'f', 1)
              .arg(double(hwm) / 1024.0, 0, 'f', 1)
              .arg(rssMinute2_ >= 0 ? QString::number(double(rssMinute2_) / 1024.0, 'f', 1)
                                    : QStringLiteral("-"))
              .arg(double(lastRss_) / 1024.0, 0, 'f', 1)
              .arg(growth == -1 ? QStringLiteral("- (under 2 minutes)")
                                : QStringLiteral("%1 MB").arg(double(growth) / 1024.0, 0, 'f', 1)));
    print(
        QStringLiteral("summary: worst GUI timer lateness %1 ms (minute %2, after %3); stall goal "
                       "%4 ms: %5; minutes over the goal %6")
            .arg(worst_)
            .arg(worstAtMinute_)
            .arg(worstAfter_)
            .arg(kStallGoalMs)
            .arg(worst_ < kStallGoalMs ? QStringLiteral("within") : QStringLiteral("OVER"))
            .arg(minutesOverGoal_));
    print(QStringLiteral("summary: %1")
              .arg(failed ? QStringLiteral("FAILED (exception)")
                          : QStringLiteral("no crash, no exception")));
    if (window_.worker()->state() == SimulatorState::Executing) window_.worker()->hold();
    QTimer::singleShot(0, &window_, [this] {
        window_.close();
        QCoreApplication::exit(exitCode_);
    });
}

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

    Soak soak(window, options, work, scenario);
    soak.start();
    const int code = app.exec();
    if (!options.keep.isEmpty())
        std::printf("soak: the work folder %s is kept\n", qPrintable(work));
    return soak.finished() ? code : 1;
}
