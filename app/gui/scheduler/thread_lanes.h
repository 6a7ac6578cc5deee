#pragma once
// The scheduler's threads side by side as lanes (thesis Fig 6.61), and a "new thread" lane that
// the panel keeps in view beside them however many there are (newThreadLane(): this widget does
// not lay it out). Dragging a task onto another lane asks for `assign TASK THREAD` (the new-thread
// lane gives the next thread number, which the kernel makes); editing a period asks for
// `reschedule`. A task dropped back on its own lane stays where it is, with the reason
// (orderRefused): within a thread tasks run in schedule order, which is what keeps every result
// the same bits whatever the threads (docs/design.md, "Threads").
// The lanes only ask (assignRequested, rescheduleRequested): the panel steers, and what they show
// next comes from the kernel's next reading, so a refused command leaves them as the kernel is.
// The drag is the lanes' own (press, move, release over a lane) rather than QDrag's, so it
// runs no nested event loop and a test drives it with plain mouse events.

#include <QPoint>
#include <QString>
#include <QWidget>
#include <vector>

class QHBoxLayout;

namespace leme::gui::scheduler {

struct SchedulerReading;
class ThreadLane;

class ThreadLanes : public QWidget {
    Q_OBJECT
  public:
    explicit ThreadLanes(QWidget* parent = nullptr);

    void setReading(const SchedulerReading& reading);
    void clear();
    int threadCount() const { return int(lanes_.size()); }
    ThreadLane* lane(int thread) const;
    ThreadLane* newThreadLane() const { return newThread_; }

  Q_SIGNALS:
    void assignRequested(const QString& task, int thread);
    void rescheduleRequested(const QString& task, const QString& periodAndOffset);
    void orderRefused(const QString& why);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    ThreadLane* laneAt(const QPoint& globalPoint) const;
    ThreadLane* laneOf(const QObject* dragSurface) const;
    void setDropTarget(ThreadLane* lane);
    void endDrag();

    QHBoxLayout* row_;
    std::vector<ThreadLane*> lanes_;  // thread k at k
    ThreadLane* newThread_;
    // The drag: the task pressed on, where, and the lane it would land on.
    QString pressedTask_;
    int pressedThread_ = 0;
    QPoint pressedAt_;
    bool dragging_ = false;
    ThreadLane* target_ = nullptr;
};

}  // namespace leme::gui::scheduler
