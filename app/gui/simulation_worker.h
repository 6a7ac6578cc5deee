#pragma once
// The kernel in its own thread. The thread loads the scenario (which may take seconds) and then
// runs Simulator::serve(); commands go in through the kernel's queue. Frames come out latest-wins:
// an instant observer copies every field into a back buffer and swaps it with a shared one under
// a mutex; a 16 ms timer on the GUI thread takes the newest and emits frameReady. So the GUI sees
// at most 60 frames a second however many instants an AFAP run makes, and never waits on the
// kernel: answers to commands are futures the same timer polls.

#include <QObject>
#include <QStringList>
#include <QTimer>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "app/gui/field_history.h"
#include "kernel/logger.h"
#include "kernel/model_registry.h"
#include "kernel/simulator.h"
#include "views/command_sender.h"
#include "views/model_tree_structure.h"
#include "views/simulation_frame.h"

class QThread;

namespace leme::gui {

class SimulationWorker : public QObject, public views::CommandSender {
    Q_OBJECT
  public:
    using Task = std::function<Result(Simulator&)>;

    explicit SimulationWorker(QObject* parent = nullptr);
    ~SimulationWorker() override;

    // Closes what is open, then loads `scenario` in the worker thread; `loaded` tells the outcome.
    void open(const QString& scenario);
    // Asks the loop to exit and joins the thread.
    void close();

    bool isLoading() const { return loading_; }
    bool isReady() const { return ready_; }
    QString scenario() const { return scenario_; }
    // Metadata only (fields(), models(), their names and units): values belong to the
    // simulation thread. Null until loaded.
    const Simulator* simulator() const { return ready_ ? simulator_.get() : nullptr; }
    // For another front end that steers through the kernel's own queue (Simulator::post, from
    // any thread), as the Share server does: never to read values from this thread.
    Simulator* postTarget() const { return ready_ ? simulator_.get() : nullptr; }
    const views::FrameLayout& layout() const { return layout_; }
    // The model tree's rows, read on the simulation thread at load.
    const views::ModelTreeStructure& treeStructure() const { return treeStructure_; }
    const views::SimulationFrame& frame() const { return front_; }
    // The recent past of the plottable fields, recorded on the simulation thread.
    const FieldHistory& history() const { return history_; }
    FieldHistory& history() { return history_; }
    TaiNanoseconds epoch() const { return epoch_; }
    // The scenario's identity (Simulator::identity), taken on the simulation thread at load.
    std::uint64_t identity() const { return identity_; }
    SimulatorState state() const;
    Speed speed() const { return speed_; }

    void run();
    void hold();
    void step();
    // Runs until the first instant at or after `time`, then holds.
    void runUntil(Nanoseconds time);
    void setSpeed(const Speed& speed);

    void send(const SteeringCommand& command, Answer answer) override;
    // Runs `task` on the simulation thread between instants; the answer comes on the GUI thread.
    void runTask(Task task, Answer answer);

  Q_SIGNALS:
    void loaded(bool ok, const QStringList& errors);
    void frameReady(const leme::views::SimulationFrame& frame);
    void logEntries(const std::vector<leme::LogEntry>& entries);
    void breakpointHit(const QString& message);
    // The wiring changed, or a scenario's first frame came: what shows links reads them again.
    void topologyChanged();
    // In close(), once the simulation thread has stopped and before the simulator goes: what
    // only that thread used may now be finished on the GUI thread.
    void threadStopped();
    // The scenario was let go (close() or another open()): nothing of it may be read now.
    void closed();
    // The simulation thread has loaded (its outcome waits in outcome_): for finishLoading().
    void loadFinished(QPrivateSignal);

  private:
    struct Pending {
        std::future<Result> answer;
        Answer reply;
    };
    // Stops the simulation thread and lets go of the scenario (`closed`); gives back the
    // simulator, for the caller to destroy.
    std::unique_ptr<Simulator> stop();
    void threadBody(const QString& scenario, int generation);
    void finishLoading();
    void captureFrame();  // on the simulation thread
    void postCapture();
    void tick();
    void pollAnswers();
    void pollLog();

    ModelRegistry registry_;
    QThread* thread_ = nullptr;
    QTimer timer_;
    std::unique_ptr<Simulator> simulator_;
    views::FrameLayout layout_;
    views::ModelTreeStructure treeStructure_;
    FieldHistory history_;
    TaiNanoseconds epoch_ = 0;
    std::uint64_t identity_ = 0;
    QString scenario_;
    int openGeneration_ = 0;  // a load that finishes after close() or a newer open() is dropped
    bool loading_ = false;
    bool ready_ = false;
    std::uint64_t shownLinksRevision_ = ~std::uint64_t{0};  // none yet: the first frame tells
    Speed speed_;  // GUI thread: the scenario's pace at load, then what setSpeed() asked

    // Closing while the thread still loads: it must not enter serve() once close() has run.
    // The thread's load outcome waits here for finishLoading() on the GUI thread.
    struct LoadOutcome {
        int generation = 0;
        bool ok = false;
        QStringList errors;
        Speed speed;
    };
    std::mutex lifecycleMutex_;
    bool closing_ = false;
    Simulator* serving_ = nullptr;
    std::optional<LoadOutcome> outcome_;

    // The frames: back_ on the simulation thread, shared_ under the mutex, front_ on the GUI.
    std::mutex frameMutex_;
    views::SimulationFrame back_;
    views::SimulationFrame shared_;
    bool fresh_ = false;
    views::SimulationFrame front_;
    std::uint64_t nextSerial_ = 1;       // simulation thread
    std::optional<Nanoseconds> stopAt_;  // simulation thread

    std::vector<Pending> pending_;
    std::uint64_t lastLogSequence_ = 0;
};

}  // namespace leme::gui
