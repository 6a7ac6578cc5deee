#include "app/gui/scheduler/scheduler_panel.h"

#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <map>
#include <memory>
#include <vector>

#include "kernel/entry_point.h"
#include "kernel/journal.h"
#include "kernel/scheduler.h"
#include "kernel/simulator.h"

namespace leme::gui::scheduler {

namespace {
enum Column { kTask, kEntryPoints, kPeriod, kNext, kRepeat, kLast, kMean, kMax, kLoad, kColumns };

struct TaskRow {
    QString name;
    QString entryPoints;
    Nanoseconds period = -1;  // -1: not scheduled
    Nanoseconds next = 0;
    std::int64_t repeat = 0;
    TaskTiming timing;
};

QString seconds(Nanoseconds ns) { return QString::number(nanosecondsToSeconds(ns), 'g', 9); }
QString microseconds(double ns) { return QString::number(ns * 1e-3, 'f', 1); }
}  // namespace

SchedulerPanel::SchedulerPanel(Poster poster, views::CommandSender* sender, QWidget* parent)
    : QWidget(parent), poster_(std::move(poster)), sender_(sender) {
    setObjectName(QStringLiteral("SchedulerPanel"));
    table_ = new QTableWidget(0, kColumns, this);
    table_->setHorizontalHeaderLabels({tr("Task"), tr("Entry points"), tr("Period"), tr("Next run"),
                                       tr("Runs left"), tr("Last (µs)"), tr("Mean (µs)"),
                                       tr("Max (µs)"), tr("Load (%)")});
    table_->setToolTip(
        tr("Processing time: wall-clock time of each task's run, and the share of its period "
           "it takes at real time"));
    table_->horizontalHeader()->setSectionResizeMode(kEntryPoints, QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->setWordWrap(false);  // one line a task; the entry points' tooltip has them all
    table_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(table_, &QWidget::customContextMenuRequested, this, &SchedulerPanel::showContextMenu);
    auto* refreshButton = new QPushButton(tr("Refresh"), this);
    connect(refreshButton, &QPushButton::clicked, this, &SchedulerPanel::refresh);
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(0, 0, 0, 0);
    box->addWidget(table_);
    box->addWidget(refreshButton, 0, Qt::AlignRight);
    timer_ = new QTimer(this);
    timer_->setInterval(1000);
    connect(timer_, &QTimer::timeout, this, [this] {
        if (isVisible()) refresh();
    });
}

void SchedulerPanel::setActive(bool active) {
    active_ = active;
    if (!active) {
        table_->setRowCount(0);
        timer_->stop();
        return;
    }
    timer_->start();
    refresh();
}

void SchedulerPanel::refresh() {
    if (!active_ || !poster_) return;
    auto rows = std::make_shared<std::vector<TaskRow>>();
    QPointer<SchedulerPanel> self(this);
    poster_(
        [rows](Simulator& sim) {
            Scheduler& scheduler = sim.scheduler();
            std::map<const leme::Task*, ScheduledEvent> events;
            for (const ScheduledEvent& e : scheduler.pending()) events.emplace(e.task, e);
            for (const auto& task : scheduler.tasks()) {
                TaskRow row;
                row.name = QString::fromStdString(task->name);
                QStringList names;
                for (const EntryPoint* e : task->entryPoints) {
                    if (e) names << QString::fromStdString(e->path);
                }
                row.entryPoints = names.join(QStringLiteral(", "));
                row.timing = task->timing;
                if (auto it = events.find(task.get()); it != events.end()) {
                    row.period = it->second.period;
                    row.next = it->second.nextTime;
                    row.repeat = it->second.repeat;
                }
                rows->push_back(row);
            }
            return Result::success();
        },
        [self, rows](const Result& result) {
            if (!self || !result.ok) return;
            QTableWidget* table = self->table_;
            table->setRowCount(int(rows->size()));
            for (int i = 0; i < int(rows->size()); ++i) {
                const TaskRow& row = (*rows)[std::size_t(i)];
                const bool scheduled = row.period >= 0;
                table->setItem(i, kTask, new QTableWidgetItem(row.name));
                auto* entries = new QTableWidgetItem(row.entryPoints);
                entries->setToolTip(row.entryPoints);
                table->setItem(i, kEntryPoints, entries);
                table->setItem(
                    i, kPeriod,
                    new QTableWidgetItem(!scheduled       ? tr("not scheduled")
                                         : row.period > 0 ? tr("%1 s").arg(seconds(row.period))
                                                          : tr("once")));
                table->setItem(i, kNext,
                               new QTableWidgetItem(scheduled ? tr("%1 s").arg(seconds(row.next))
                                                              : QString()));
                table->setItem(
                    i, kRepeat,
                    new QTableWidgetItem(!scheduled       ? QString()
                                         : row.repeat < 0 ? tr("for ever")
                                                          : QString::number(row.repeat)));
                const bool measured = row.timing.runs > 0;
                auto number = [&](int column, const QString& text) {
                    auto* item = new QTableWidgetItem(measured ? text : QString());
                    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                    table->setItem(i, column, item);
                };
                number(kLast, microseconds(double(row.timing.lastNs)));
                number(kMean, microseconds(row.timing.meanNs()));
                number(kMax, microseconds(double(row.timing.maxNs)));
                // The share of wall time the task needs at real time: mean / period.
                number(kLoad, scheduled && row.period > 0
                                  ? QString::number(
                                        100.0 * row.timing.meanNs() / double(row.period), 'f', 3)
                                  : QString());
            }
            Q_EMIT self->refreshed();
        });
}

void SchedulerPanel::showContextMenu(const QPoint& position) {
    const QTableWidgetItem* item = table_->itemAt(position);
    if (!item || !sender_) return;
    const QString task = table_->item(item->row(), kTask)->text();
    QMenu menu(this);
    menu.addAction(tr("Reschedule…"), this, [this, task] {
        bool ok = false;
        const QString text = QInputDialog::getText(
            this, tr("Reschedule %1").arg(task),
            tr("New period in seconds, and an optional offset (the task runs at offset + k × "
               "period):"),
            QLineEdit::Normal, {}, &ok);
        if (ok) reschedule(task, text);
    });
    menu.exec(table_->viewport()->mapToGlobal(position));
}

void SchedulerPanel::reschedule(const QString& task, const QString& periodAndOffset) {
    SteeringCommand command;
    std::size_t bad = 0;
    std::string why;
    if (!parseSteeringArguments(SteeringAction::Reschedule,
                                (task + QLatin1Char(' ') + periodAndOffset).toStdString(), command,
                                bad, why)) {
        QMessageBox::warning(this, tr("Reschedule %1").arg(task), QString::fromStdString(why));
        return;
    }
    QPointer<SchedulerPanel> self(this);
    sender_->send(command, [self, task](const Result& result) {
        if (!self) return;
        if (!result.ok) {
            QMessageBox::warning(self, SchedulerPanel::tr("Reschedule %1").arg(task),
                                 QString::fromStdString(result.message));
        }
        self->refresh();
    });
}

}  // namespace leme::gui::scheduler
