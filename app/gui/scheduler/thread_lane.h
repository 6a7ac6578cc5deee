#pragma once
// One lane of the scheduler panel: a thread with its tasks in schedule order (name, period, the
// last and the mean processing time), or the "new thread" lane a task is dropped on to make a
// thread. A task's period is edited in place; the lane only says so (periodEdited), the panel
// steers. Updated in place from each reading: rows are rebuilt only when the lane's tasks change.

#include <QFrame>
#include <QString>
#include <QStringList>
#include <vector>

class QLabel;
class QTableWidget;
class QTableWidgetItem;

namespace leme {
struct TaskTiming;
}

namespace leme::gui::scheduler {

struct TaskReading;

class ThreadLane : public QFrame {
    Q_OBJECT
  public:
    enum Column { kTask, kPeriod, kTimes, kColumns };
    static constexpr int kNewThread = -1;

    // `thread` >= 0, or kNewThread for the lane that makes one.
    explicit ThreadLane(int thread, QWidget* parent = nullptr);

    int thread() const { return thread_; }
    // This lane's tasks and its thread's busy time per instant (none for the new-thread lane).
    void setTasks(const std::vector<const TaskReading*>& tasks, const TaskTiming* busy);
    QStringList taskNames() const { return names_; }
    // The task under a point of the table's viewport (empty: none).
    QString taskAt(const QPoint& viewportPoint) const;
    // Where a task's row is, in the table's viewport (for tests and the drag).
    QRect taskRect(const QString& task) const;
    // The lane a dragged task would land on.
    void setDropTarget(bool target);
    QTableWidget* table() const { return table_; }  // null for the new-thread lane
    QWidget* dragSurface() const;                   // what takes the mouse

  Q_SIGNALS:
    void periodEdited(const QString& task, const QString& text);

  private:
    void rebuildRows();
    void onItemChanged(QTableWidgetItem* item);

    int thread_;
    QLabel* title_;
    QLabel* placeholder_ = nullptr;
    QTableWidget* table_ = nullptr;
    QStringList names_;
    bool updating_ = false;  // our own writes are not edits
};

}  // namespace leme::gui::scheduler
