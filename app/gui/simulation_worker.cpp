#include "app/gui/simulation_worker.h"

#include <QThread>
#include <chrono>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace leme::gui {

namespace {
constexpr int kFrameIntervalMs = 16;  // at most ~60 frames a second reach the GUI

// The simulation gives way to the GUI thread: at AFAP it wants a whole core, and on a busy
// machine the scheduler would otherwise share the cores evenly and let the GUI wait (100 ms
// with one other busy process on two cores, test_gui_stall). Linux keeps a nice value per
// thread, and the threads this one creates (the task threads) inherit it.
void yieldToTheGui() {
#ifdef __linux__
    constexpr int kSimulationNice = 10;
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kSimulationNice);
#endif
}
}  // namespace

SimulationWorker::SimulationWorker(QObject* parent) : QObject(parent) {
    models::registerAllModels(registry_);
    timer_.setInterval(kFrameIntervalMs);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &SimulationWorker::tick);
    // From the simulation thread: it carries nothing, the outcome waits in outcome_.
    connect(this, &SimulationWorker::loadFinished, this, &SimulationWorker::finishLoading,
            Qt::QueuedConnection);
}

SimulationWorker::~SimulationWorker() { close(); }

void SimulationWorker::open(const QString& scenario) {
    // The closed scenario is destroyed by the thread that loads the next one, before it loads:
    // destroyed here, it held the GUI thread 4 to 5 ms of each reopen (a branch).
    std::unique_ptr<Simulator> last = stop();
    scenario_ = scenario;
    loading_ = true;
    closing_ = false;
    ++openGeneration_;
    thread_ = QThread::create(
        [this, scenario, generation = openGeneration_, last = std::move(last)]() mutable {
            last.reset();
            threadBody(scenario, generation);
        });
    thread_->setObjectName(QStringLiteral("leme-simulation"));
    thread_->start();
}

void SimulationWorker::threadBody(const QString& scenario, int generation) {
    yieldToTheGui();
    LoadedScenario loaded = loadScenario(scenario.toStdString(), registry_);
    QStringList errors;
    for (const auto& e : loaded.errors) errors << QString::fromStdString(e);
    Simulator* sim = loaded.simulator.get();
    // The scenario's pace goes to the GUI thread with the outcome: speed_ is that thread's (it
    // reads it whenever it refreshes, also while this thread still loads).
    Speed speed;
    if (sim) {
        simulator_ = std::move(loaded.simulator);
        layout_ = views::FrameLayout(sim->fields());
        treeStructure_ = views::ModelTreeStructure::read(*sim);
        history_.setLayout(&layout_);
        epoch_ = sim->timeKeeper().epoch();
        identity_ = sim->identity();
        speed = sim->timeKeeper().speed();
        sim->addInstantObserver([this, sim](Nanoseconds time) {
            captureFrame();
            if (stopAt_ && time >= *stopAt_) {
                stopAt_.reset();
                sim->post(ControlCommand{RunRequest::Hold, std::nullopt});
            }
        });
        captureFrame();  // the state at time 0, before anything runs
    }
    // The outcome is handed over under lifecycleMutex_, which finishLoading() takes too: all this
    // thread set up (simulator_, layout_, history_, epoch_, ...) is ordered before the GUI thread
    // reads it through a std::mutex, not only through Qt's event queue (whose lock is inside Qt,
    // where TSan cannot see it; a queued lambda's captures would be read across it). The queued
    // signal carries nothing and only says when.
    {
        std::lock_guard lock(lifecycleMutex_);
        outcome_ = LoadOutcome{generation, sim != nullptr, std::move(errors), speed};
    }
    Q_EMIT loadFinished(QPrivateSignal{});
    if (!sim) return;
    {
        std::lock_guard lock(lifecycleMutex_);
        if (closing_) return;
        serving_ = sim;
    }
    if (Result r = sim->serve(); !r) sim->logger().error("Simulator", r.message);
    // The thread's last act: close() takes this lock again once the thread has finished, so all
    // it did with the simulator is ordered before close() destroys it through a std::mutex,
    // not only through QThread::wait() (whose ordering is inside Qt, where TSan cannot see it).
    std::lock_guard lock(lifecycleMutex_);
    serving_ = nullptr;
}

void SimulationWorker::finishLoading() {
    LoadOutcome outcome;
    {
        std::lock_guard lock(lifecycleMutex_);
        // None: closed while loading (close() dropped it), or already taken.
        if (!outcome_) return;
        outcome = std::move(*outcome_);
        outcome_.reset();
    }
    if (!loading_ || outcome.generation != openGeneration_) return;  // closed while loading
    const bool ok = outcome.ok;
    const QStringList& errors = outcome.errors;
    loading_ = false;
    ready_ = ok;
    if (ok) speed_ = outcome.speed;
    lastLogSequence_ = 0;
    shownLinksRevision_ = ~std::uint64_t{0};
    if (ok) {
        timer_.start();
        tick();
    }
    Q_EMIT loaded(ok, errors);
}

void SimulationWorker::close() { stop(); }  // what stop() gives back is destroyed here

std::unique_ptr<Simulator> SimulationWorker::stop() {
    if (!thread_) return nullptr;
    timer_.stop();
    {
        std::lock_guard lock(lifecycleMutex_);
        closing_ = true;
        if (serving_) serving_->post(ControlCommand{RunRequest::Exit, std::nullopt});
    }
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
    {
        std::lock_guard lock(lifecycleMutex_);  // after the thread's last unlock (threadBody)
        serving_ = nullptr;
        outcome_.reset();  // a load nobody will take now
    }
    if (simulator_) Q_EMIT threadStopped();
    const bool wasOpen = ready_ || loading_;
    ++openGeneration_;
    ready_ = false;
    loading_ = false;
    // Whatever was still waiting for an answer is answered now, so no caller is left hanging.
    // Taken out first, as pollAnswers() does, and once the worker is no longer ready: a reply may
    // post again (the scheduler panel reads again on its answer), which is then refused at once
    // instead of being pushed onto the list being answered (a use after free when it grew, found
    // by AddressSanitizer in test_gui_panels) and dropped unanswered.
    std::vector<Pending> waiting;
    waiting.swap(pending_);
    for (auto& p : waiting) {
        if (p.answer.valid() &&
            p.answer.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
            if (p.reply) p.reply(p.answer.get());
        } else if (p.reply) {
            p.reply(Result::failure(tr("the simulation was closed").toStdString()));
        }
    }
    std::unique_ptr<Simulator> last = std::move(simulator_);
    history_.setLayout(nullptr);
    layout_ = {};
    treeStructure_ = {};
    back_ = shared_ = front_ = {};
    fresh_ = false;
    stopAt_.reset();
    if (wasOpen) Q_EMIT closed();
    return last;
}

SimulatorState SimulationWorker::state() const {
    return ready_ ? simulator_->state() : SimulatorState::Building;
}

void SimulationWorker::captureFrame() {
    layout_.capture(*simulator_, back_);
    back_.serial = nextSerial_++;
    history_.record(back_);
    std::lock_guard lock(frameMutex_);
    std::swap(back_, shared_);
    fresh_ = true;
}

void SimulationWorker::postCapture() {
    // The task is queued after the command, so the frame shows what the command did.
    if (!ready_) return;
    (void)simulator_->post([this](Simulator&) {
        captureFrame();
        return Result::success();
    });
}

void SimulationWorker::run() {
    if (ready_) simulator_->post(ControlCommand{RunRequest::Run, std::nullopt});
}

void SimulationWorker::hold() {
    if (ready_) simulator_->post(ControlCommand{RunRequest::Hold, std::nullopt});
}

void SimulationWorker::step() {
    if (ready_) simulator_->post(ControlCommand{RunRequest::Step, std::nullopt});
}

void SimulationWorker::runUntil(Nanoseconds time) {
    if (!ready_) return;
    (void)simulator_->post([this, time](Simulator&) {
        stopAt_ = time;
        return Result::success();
    });
    run();
}

void SimulationWorker::setSpeed(const Speed& speed) {
    speed_ = speed;
    if (ready_) simulator_->post(ControlCommand{RunRequest::Hold, speed});
}

void SimulationWorker::send(const SteeringCommand& command, Answer answer) {
    if (!ready_) {
        if (answer) answer(Result::failure(tr("no scenario is open").toStdString()));
        return;
    }
    pending_.push_back({simulator_->post(command), std::move(answer)});
    postCapture();
}

void SimulationWorker::runTask(Task task, Answer answer) {
    if (!ready_) {
        if (answer) answer(Result::failure(tr("no scenario is open").toStdString()));
        return;
    }
    pending_.push_back({simulator_->post(std::move(task)), std::move(answer)});
    postCapture();
}

void SimulationWorker::tick() {
    if (!ready_) return;
    bool haveNew = false;
    {
        std::lock_guard lock(frameMutex_);
        if (fresh_) {
            std::swap(shared_, front_);
            fresh_ = false;
            haveNew = true;
        }
    }
    if (haveNew) {
        // New wiring (a command, a replayed journal, a restore, or the scenario just loaded).
        if (front_.linksRevision != shownLinksRevision_) {
            shownLinksRevision_ = front_.linksRevision;
            Q_EMIT topologyChanged();
        }
        Q_EMIT frameReady(front_);
    }
    pollAnswers();
    pollLog();
}

void SimulationWorker::pollAnswers() {
    // Answers are taken out before replying: a reply may send another command.
    std::vector<Pending> ready;
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (it->answer.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
            ready.push_back(std::move(*it));
            it = pending_.erase(it);
        } else {
            ++it;
        }
    }
    for (auto& p : ready) {
        const Result result = p.answer.get();
        if (p.reply) p.reply(result);
    }
}

void SimulationWorker::pollLog() {
    std::vector<LogEntry> entries = simulator_->logger().entriesAfter(lastLogSequence_);
    if (entries.empty()) return;
    lastLogSequence_ = entries.back().sequence;
    for (const LogEntry& e : entries) {
        if (e.level == LogLevel::Event && e.source == "Breakpoint") {
            Q_EMIT breakpointHit(QString::fromStdString(e.message));
        }
    }
    Q_EMIT logEntries(entries);
}

}  // namespace leme::gui
