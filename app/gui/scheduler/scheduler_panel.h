#pragma once
// The scheduler panel (thesis 6.12-6.13, Fig 6.61): the threads as lanes with their tasks, a live
// plot of the cycle time per thread and of each task's processing time, and a table of every
// task (entry points, period, next run, runs left, times, load). Dragging a task to another lane
// sends `assign TASK THREAD` (the "new thread" lane makes one), editing its period sends
// `reschedule TASK PERIOD [OFFSET]`, both through the one steering path (SteeringController:
// journaled, refused during playback with the reason, undoable: the panel gives the controller
// the thread or the schedule the task had). A refusal shows under the lanes, nothing applied.
// What the panel shows is read on the simulation thread by a posted task, kReadMs apart while
// shown (never per frame), and updated in place; the plot takes a point every kPlotMs.

#include <QElapsedTimer>
#include <QWidget>
#include <functional>

#include "app/gui/scheduler/scheduler_reading.h"
#include "kernel/result.h"

class QLabel;
class QTabWidget;
class QTableWidget;
class QTimer;

namespace leme {
class Simulator;
struct SteeringCommand;
}  // namespace leme

namespace leme::gui {
class SteeringController;
}

namespace leme::gui::scheduler {

class SchedulerPlot;
class ThreadLanes;

class SchedulerPanel : public QWidget {
    Q_OBJECT
  public:
    using Task = std::function<Result(Simulator&)>;
    using Answer = std::function<void(const Result&)>;
    using Poster = std::function<void(Task, Answer)>;
    static constexpr int kReadMs = 250;
    static constexpr int kPlotMs = 1000;  // a point a second: the mean over that second

    SchedulerPanel(Poster poster, SteeringController* steering, QWidget* parent = nullptr);

    void setActive(bool active);  // a scenario is loaded
    // The same scenario opens again: no reading until setActive(true), and the lanes and the
    // task table stay (its threads and tasks are the same): making them again was 3 ms of
    // each branch.
    void pause();
    // Reads the scheduler now (refreshed() when the reading is shown).
    void refresh();
    // `assign TASK THREAD`, as a drop on a lane sends it.
    void assign(const QString& task, int thread);
    // `reschedule TASK <periodAndOffset>`, as an edited period sends it; bad text is refused
    // with the reason, nothing sent.
    void reschedule(const QString& task, const QString& periodAndOffset);

    ThreadLanes* lanes() const { return lanes_; }
    SchedulerPlot* plot() const { return plot_; }
    QTableWidget* table() const { return table_; }
    QTabWidget* tabs() const { return tabs_; }
    const SchedulerReading& reading() const { return reading_; }
    // The last refusal (parse error, playback, the kernel's answer), empty after a success.
    QString message() const;

  Q_SIGNALS:
    void refreshed();

  private:
    void showReading(const SchedulerReading& reading);
    void fillTable();
    void send(const SteeringCommand& command, const QString& previous);
    void showMessage(const QString& text);

    Poster poster_;
    SteeringController* steering_;
    QTabWidget* tabs_;
    ThreadLanes* lanes_;
    SchedulerPlot* plot_;
    QTableWidget* table_;
    QLabel* message_;
    QTimer* timer_;
    SchedulerReading reading_;
    bool active_ = false;
    static constexpr int kGiveUpMs = 2000;
    QElapsedTimer readStarted_;
    QElapsedTimer plotted_;
    bool readPending_ = false;
    bool rereadWanted_ = false;
};

}  // namespace leme::gui::scheduler
