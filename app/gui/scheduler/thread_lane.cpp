#include "app/gui/scheduler/thread_lane.h"

#include <QHeaderView>
#include <QLabel>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/gui/scheduler/scheduler_reading.h"

namespace leme::gui::scheduler {

namespace {
QString milliseconds(double ns) { return QString::number(ns * 1e-6, 'f', 3); }

// A table that says whether a cell's editor is open (the view keeps its state protected).
class LaneTable : public QTableWidget {
  public:
    using QTableWidget::QTableWidget;
    bool editing() const { return state() == EditingState; }
};

// Writes only what changed: a repaint costs nothing when nothing is new.
void setText(QTableWidgetItem* item, const QString& text) {
    if (item->text() != text) item->setText(text);
}
}  // namespace

ThreadLane::ThreadLane(int thread, QWidget* parent) : QFrame(parent), thread_(thread) {
    setObjectName(thread == kNewThread ? QStringLiteral("NewThreadLane")
                                       : QStringLiteral("ThreadLane%1").arg(thread));
    setDropTarget(false);
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(4, 4, 4, 4);
    title_ = new QLabel(this);
    title_->setMinimumWidth(0);  // a long title is cut, it never widens the lane
    box->addWidget(title_);
    if (thread == kNewThread) {
        title_->setText(tr("New thread"));
        placeholder_ = new QLabel(tr("Drop a task here to run it on a thread of its own"), this);
        placeholder_->setWordWrap(true);
        placeholder_->setAlignment(Qt::AlignCenter);
        placeholder_->setEnabled(false);
        box->addWidget(placeholder_, 1);
        // Narrow: it stays in view beside the lanes, and the lanes need the width.
        setMinimumWidth(140);
        setMaximumWidth(170);
        return;
    }
    title_->setText(thread == 0 ? tr("Thread 0 (simulation)") : tr("Thread %1").arg(thread));
    table_ = new LaneTable(0, kColumns, this);
    table_->setHorizontalHeaderLabels({tr("Task"), tr("Period (s)"), tr("Last / mean (ms)")});
    table_->horizontalHeaderItem(kPeriod)->setToolTip(
        tr("Double-click to reschedule: a period, and optionally an offset (the task then runs at "
           "offset + k × period)"));
    table_->setToolTip(tr("Drag a task to another lane to run it on that thread"));
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setTextElideMode(Qt::ElideNone);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    table_->setWordWrap(false);
    connect(table_, &QTableWidget::itemChanged, this, &ThreadLane::onItemChanged);
    box->addWidget(table_, 1);
}

QWidget* ThreadLane::dragSurface() const {
    return table_ ? table_->viewport() : const_cast<ThreadLane*>(this);
}

void ThreadLane::setDropTarget(bool target) {
    setFrameStyle(target ? QFrame::Box | QFrame::Plain : QFrame::StyledPanel | QFrame::Raised);
    setLineWidth(target ? 2 : 1);
}

void ThreadLane::setTasks(const std::vector<const TaskReading*>& tasks, const TaskTiming* busy) {
    if (!table_) return;
    if (busy && busy->runs > 0) {
        const QString mean = milliseconds(busy->meanNs());
        title_->setText(thread_ == 0 ? tr("Thread 0 (simulation): %1 ms an instant").arg(mean)
                                     : tr("Thread %1: %2 ms an instant").arg(thread_).arg(mean));
    }
    QStringList names;
    for (const TaskReading* t : tasks) names << t->name;
    updating_ = true;
    if (names != names_) {
        names_ = names;
        rebuildRows();
    }
    // The cell being edited keeps what the user types.
    const QTableWidgetItem* editing =
        static_cast<const LaneTable*>(table_)->editing() ? table_->currentItem() : nullptr;
    for (int row = 0; row < int(tasks.size()); ++row) {
        const TaskReading& t = *tasks[std::size_t(row)];
        QTableWidgetItem* period = table_->item(row, kPeriod);
        if (period != editing) {
            setText(period, !t.scheduled()  ? tr("not scheduled")
                            : t.period == 0 ? tr("once")
                            : t.offset == 0 ? secondsText(t.period)
                                            : t.scheduleText());
        }
        const bool measured = t.timing.runs > 0;
        setText(table_->item(row, kTimes), measured ? milliseconds(double(t.timing.lastNs)) +
                                                          QStringLiteral(" / ") +
                                                          milliseconds(t.timing.meanNs())
                                                    : QString());
    }
    updating_ = false;
    // As wide as its columns: the lanes scroll rather than cut a lane's times off.
    const int width = table_->horizontalHeader()->length() + 2 * table_->frameWidth() +
                      table_->verticalScrollBar()->sizeHint().width();
    if (table_->minimumWidth() != width) table_->setMinimumWidth(width);
}

void ThreadLane::rebuildRows() {
    table_->setRowCount(int(names_.size()));
    for (int row = 0; row < int(names_.size()); ++row) {
        auto* name = new QTableWidgetItem(names_[row]);
        name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        table_->setItem(row, kTask, name);
        auto* period = new QTableWidgetItem;
        period->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
        table_->setItem(row, kPeriod, period);
        auto* times = new QTableWidgetItem;
        times->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        times->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(row, kTimes, times);
    }
}

void ThreadLane::onItemChanged(QTableWidgetItem* item) {
    if (updating_ || item->column() != kPeriod) return;
    const int row = item->row();
    if (row < 0 || row >= int(names_.size())) return;
    Q_EMIT periodEdited(names_[row], item->text().trimmed());
}

QString ThreadLane::taskAt(const QPoint& viewportPoint) const {
    if (!table_) return {};
    const QTableWidgetItem* item = table_->itemAt(viewportPoint);
    return item && item->row() < int(names_.size()) ? names_[item->row()] : QString();
}

QRect ThreadLane::taskRect(const QString& task) const {
    const int row = int(names_.indexOf(task));
    if (!table_ || row < 0) return {};
    return table_->visualItemRect(table_->item(row, kTask));
}

}  // namespace leme::gui::scheduler
