// The soak's loop: the start (counters connected to the window's signals, the timers), the
// GUI timer probe, the memory samples, and each round's pick of an action by its weight.

#include "bench/soak/soak.h"

#include <QAction>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QPushButton>
#include <cstdio>

#include "app/gui/binding/binding_manager.h"
#include "app/gui/binding/field_binding.h"
#include "app/gui/history/history_panel.h"
#include "app/gui/simulation_worker.h"
#include "app/gui/steering/steering_controller.h"
#include "bench/soak/soak_measure.h"
#include "kernel/simulator.h"

using namespace leme::gui;

namespace leme::soak {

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
    // The kernel's errors (a failing instant, a refused journal entry) are counted, and the
    // first ones printed: they say why a run held by itself.
    connect(window_.worker(), &SimulationWorker::logEntries, this,
            [this](const std::vector<LogEntry>& entries) {
                for (const LogEntry& entry : entries) {
                    if (entry.level != LogLevel::Error) continue;
                    ++kernelErrors_;
                    lastKernelError_ = QString::fromStdString(formatLogEntry(entry));
                    if (kernelErrors_ <= 20)
                        print(QStringLiteral("soak: %1 s: kernel error: %2")
                                  .arg(double(wall_.elapsed()) / 1000.0, 0, 'f', 1)
                                  .arg(lastKernelError_));
                }
            });
    connect(&window_, &MainWindow::scenarioLoaded, this, [this](bool ok) {
        ++loads_;
        if (ok) collectFields();
        forced_.clear();  // a reload starts from the scenario's values
        lastSimTime_ = -1;
        simMovedAtMs_ = wall_.elapsed();
        runPressed_ = false;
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
    const qint64 traceMs = static_cast<SoakApplication*>(QCoreApplication::instance())->traceMs;
    if (late >= 1000 || (traceMs > 0 && late >= traceMs))
        std::fprintf(stderr, "soak: %.1f s: the GUI timer fired %lld ms late (after %s)\n",
                     double(wall_.elapsed()) / 1000.0, static_cast<long long>(late),
                     qPrintable(lastAction_));
    const qint64 own = std::max<qint64>(
        0, late - static_cast<qint64>(machineWaits_.since(double(now - lastProbe_))));
    if (late > minuteWorst_) minuteWorst_ = late;
    if (own > minuteWorstOwn_) {
        minuteWorstOwn_ = own;
        minuteWorstAfter_ = lastAction_;
    }
    expected_ = now + kProbeMs;
    lastProbe_ = now;
}

void Soak::sampleMemory() {
    lastRss_ = readStatusKb("VmRSS");
    peakRss_ = std::max(peakRss_, lastRss_);
    lastHeap_ = heapInUseKb();
    peakHeap_ = std::max(peakHeap_, lastHeap_);
}

void Soak::scheduleNext() {
    if (finished_) return;
    const int delay = std::uniform_int_distribution<int>(200, 1000)(rng_);
    QTimer::singleShot(delay, this, &Soak::act);
}

// File > Open recent, the scenario again: what a user does when the run cannot go on.
void Soak::reopen(const QString& why) {
    print(QStringLiteral("soak: %1 s: %2; opening the scenario again")
              .arg(double(wall_.elapsed()) / 1000.0, 0, 'f', 1)
              .arg(why));
    count("reopen");
    lastAction_ = QStringLiteral("reopen");
    playbackSinceMs_ = -1;
    window_.openScenario(scenario_);
}

// The script wants the run going unless it held it itself. A simulation that stands for 2 s (a
// load, a restore or a branch leaves it held) gets Run; one that still stands 20 s after that
// (each Run held again at once by a failing instant) is opened again, as a user would.
bool Soak::reopenIfStuck(qint64 now) {
    const Nanoseconds simTime = window_.worker()->frame().simulationTime;
    if (simTime != lastSimTime_ || resumeAtMs_ >= 0) {  // moved, or held by the script itself
        lastSimTime_ = simTime;
        simMovedAtMs_ = now;
        runPressed_ = false;
        return false;
    }
    if (!runPressed_ && now - simMovedAtMs_ > 2000) {
        if (window_.worker()->state() != SimulatorState::Executing &&
            window_.runHoldAction()->isEnabled()) {
            window_.runHoldAction()->trigger();
            count("run/hold", "run");
        }
        runPressed_ = true;
        simMovedAtMs_ = now;
        return false;
    }
    if (now - simMovedAtMs_ <= 20000) return false;
    ++stuckReopens_;
    // Where it stood, for the report: the simulator's state, whether Run could be pressed, the
    // pace, and the kernel's last error.
    SimulationWorker* worker = window_.worker();
    reopen(QStringLiteral("the simulation has not moved for 20 s after Run (state %1, Run %2, "
                          "pace %3, last kernel error: %4)")
               .arg(QLatin1String(simulatorStateName(worker->state())))
               .arg(window_.runHoldAction()->isEnabled() ? QStringLiteral("enabled")
                                                         : QStringLiteral("disabled"))
               .arg(worker->speed().mode == SpeedMode::Afap ? QStringLiteral("AFAP")
                                                            : QStringLiteral("paced"))
               .arg(lastKernelError_.isEmpty() ? QStringLiteral("none") : lastKernelError_));
    return true;
}

// What the script puts back by itself: a hold or a slower pace lasts a few seconds, a playback
// ends in a branch (or, when that fails, the scenario opened again), a run that cannot go on is
// opened again.
void Soak::keepRunning() {
    const qint64 now = wall_.elapsed();
    SimulationWorker* worker = window_.worker();
    if (!worker->isReady()) return;
    if (inPlayback()) {
        // A playback ends in a branch: the script's own after 15 s, if no random one came.
        if (playbackSinceMs_ < 0) {
            playbackSinceMs_ = now;
            branchPressed_ = false;
        }
        if (!branchPressed_ && now - playbackSinceMs_ > 15000) {
            branchPressed_ = true;
            QPushButton* button = window_.historyPanel()->branchButton();
            if (button->isEnabled()) {
                button->click();
                count("branch", "after 15 s");
            }
        }
        if (now - playbackSinceMs_ > 30000)
            reopen(QStringLiteral("playback for 30 s, its branch refused"));
        return;
    }
    playbackSinceMs_ = -1;
    if (reopenIfStuck(now)) return;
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

}  // namespace leme::soak
