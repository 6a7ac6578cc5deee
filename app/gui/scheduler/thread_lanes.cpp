#include "app/gui/scheduler/thread_lanes.h"

#include <QApplication>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QTableWidget>

#include "app/gui/scheduler/scheduler_reading.h"
#include "app/gui/scheduler/thread_lane.h"

namespace leme::gui::scheduler {

ThreadLanes::ThreadLanes(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("ThreadLanes"));
    row_ = new QHBoxLayout(this);
    row_->setContentsMargins(0, 0, 0, 0);
    newThread_ = new ThreadLane(ThreadLane::kNewThread, this);  // the panel places it
    newThread_->dragSurface()->installEventFilter(this);
    row_->addStretch(1);  // lanes as wide as their tasks, side by side from the left
}

ThreadLane* ThreadLanes::lane(int thread) const {
    if (thread == ThreadLane::kNewThread) return newThread_;
    return thread >= 0 && thread < int(lanes_.size()) ? lanes_[std::size_t(thread)] : nullptr;
}

void ThreadLanes::clear() {
    endDrag();
    for (ThreadLane* lane : lanes_) delete lane;
    lanes_.clear();
}

void ThreadLanes::setReading(const SchedulerReading& reading) {
    // Lanes are made as threads appear; the kernel never removes a thread while a scenario runs.
    while (lanes_.size() < reading.threadCount) {
        auto* lane = new ThreadLane(int(lanes_.size()), this);
        lane->dragSurface()->installEventFilter(this);
        connect(lane, &ThreadLane::periodEdited, this, &ThreadLanes::rescheduleRequested);
        row_->insertWidget(int(lanes_.size()), lane, 0);
        lanes_.push_back(lane);
    }
    while (lanes_.size() > reading.threadCount) {  // another scenario, with fewer threads
        if (target_ == lanes_.back()) endDrag();
        delete lanes_.back();
        lanes_.pop_back();
    }
    for (std::size_t k = 0; k < lanes_.size(); ++k) {
        std::vector<const TaskReading*> tasks;
        for (const TaskReading& t : reading.tasks) {
            if (t.thread == k) tasks.push_back(&t);
        }
        lanes_[k]->setTasks(tasks, k < reading.threads.size() ? &reading.threads[k] : nullptr);
    }
}

ThreadLane* ThreadLanes::laneOf(const QObject* dragSurface) const {
    if (newThread_->dragSurface() == dragSurface) return newThread_;
    for (ThreadLane* lane : lanes_) {
        if (lane->dragSurface() == dragSurface) return lane;
    }
    return nullptr;
}

ThreadLane* ThreadLanes::laneAt(const QPoint& globalPoint) const {
    auto contains = [&](const ThreadLane* lane) {
        if (!lane->isVisible() || !lane->rect().contains(lane->mapFromGlobal(globalPoint))) {
            return false;
        }
        // And inside every parent: a lane scrolled out of view is not under the pointer.
        for (const QWidget* w = lane->parentWidget(); w; w = w->parentWidget()) {
            if (!w->rect().contains(w->mapFromGlobal(globalPoint))) return false;
        }
        return true;
    };
    if (contains(newThread_)) return newThread_;
    for (ThreadLane* lane : lanes_) {
        if (contains(lane)) return lane;
    }
    return nullptr;
}

void ThreadLanes::setDropTarget(ThreadLane* lane) {
    if (lane == target_) return;
    if (target_) target_->setDropTarget(false);
    target_ = lane;
    if (target_) target_->setDropTarget(true);
}

void ThreadLanes::endDrag() {
    if (dragging_) QGuiApplication::restoreOverrideCursor();
    dragging_ = false;
    pressedTask_.clear();
    setDropTarget(nullptr);
}

bool ThreadLanes::eventFilter(QObject* watched, QEvent* event) {
    const QEvent::Type type = event->type();
    if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove &&
        type != QEvent::MouseButtonRelease) {
        return QWidget::eventFilter(watched, event);
    }
    auto* mouse = static_cast<QMouseEvent*>(event);
    const QPoint global = mouse->globalPosition().toPoint();
    if (type == QEvent::MouseButtonPress) {
        endDrag();
        const ThreadLane* lane = laneOf(watched);
        if (mouse->button() == Qt::LeftButton && lane) {
            pressedTask_ = lane->taskAt(mouse->position().toPoint());
            pressedThread_ = lane->thread();
            pressedAt_ = global;
        }
        return false;  // the table still selects, and a double-click still edits
    }
    if (pressedTask_.isEmpty()) return false;
    if (type == QEvent::MouseMove) {
        if (!(mouse->buttons() & Qt::LeftButton)) {
            endDrag();
            return false;
        }
        if (!dragging_ &&
            (global - pressedAt_).manhattanLength() >= QApplication::startDragDistance()) {
            dragging_ = true;
            QGuiApplication::setOverrideCursor(Qt::ClosedHandCursor);
        }
        if (dragging_) setDropTarget(laneAt(global));
        return dragging_;  // no rubber-band selection while dragging
    }
    // Release: a drop on a lane other than the task's own asks for the move.
    const bool dropped = dragging_;
    const QString task = pressedTask_;
    ThreadLane* lane = dragging_ ? laneAt(global) : nullptr;
    endDrag();
    if (!dropped) return false;
    if (lane == newThread_) {
        Q_EMIT assignRequested(task, int(lanes_.size()));
    } else if (lane && lane->thread() != pressedThread_) {
        Q_EMIT assignRequested(task, lane->thread());
    } else if (lane && lane->taskAt(lane->table()->viewport()->mapFromGlobal(global)) != task) {
        Q_EMIT orderRefused(
            tr("%1 stays where it is: within a thread, tasks run in schedule order, so that the "
               "results are the same whatever the threads. Move it to another thread instead.")
                .arg(task));
    }
    return true;
}

}  // namespace leme::gui::scheduler
