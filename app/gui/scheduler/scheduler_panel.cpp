#include "app/gui/scheduler/scheduler_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <memory>

#include "app/gui/scheduler/scheduler_plot.h"
#include "app/gui/scheduler/thread_lane.h"
#include "app/gui/scheduler/thread_lanes.h"
#include "app/gui/steering/steering_controller.h"
#include "kernel/journal.h"
#include "kernel/simulator.h"

namespace leme::gui::scheduler {

namespace {
enum Column {
    kTask,
    kEntryPoints,
    kPeriod,
    kNext,
    kRepeat,
    kLast,
    kMean,
    kMax,
    kLoad,
    kThread,
    kColumns
};

QString microseconds(double ns) { return QString::number(ns * 1e-3, 'f', 1); }
}  // namespace

SchedulerPanel::SchedulerPanel(Poster poster, SteeringController* steering, QWidget* parent)
    : QWidget(parent), poster_(std::move(poster)), steering_(steering) {
    setObjectName(QStringLiteral("SchedulerPanel"));
    lanes_ = new ThreadLanes;
    connect(lanes_, &ThreadLanes::assignRequested, this, &SchedulerPanel::assign);
    connect(lanes_, &ThreadLanes::rescheduleRequested, this, &SchedulerPanel::reschedule);
    connect(lanes_, &ThreadLanes::orderRefused, this, &SchedulerPanel::showMessage);
    auto* laneScroll = new QScrollArea;
    laneScroll->setWidget(lanes_);
    laneScroll->setWidgetResizable(true);
    laneScroll->setFrameShape(QFrame::NoFrame);
    laneScroll->setMinimumWidth(260);  // a lane at least: the splitter never squeezes it away
    // The new-thread lane stays in view at the right of the lanes, however many they are.
    auto* laneArea = new QWidget;
    auto* laneRow = new QHBoxLayout(laneArea);
    laneRow->setContentsMargins(0, 0, 0, 0);
    laneRow->addWidget(laneScroll, 1);
    laneRow->addWidget(lanes_->newThreadLane());
    plot_ = new SchedulerPlot;
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(laneArea);
    split->addWidget(plot_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setSizes({640, 360});  // two lanes and "new thread" side by side, then the plot
    split->setChildrenCollapsible(false);

    table_ = new QTableWidget(0, kColumns);
    table_->setHorizontalHeaderLabels({tr("Task"), tr("Entry points"), tr("Period"), tr("Next run"),
                                       tr("Runs left"), tr("Last (µs)"), tr("Mean (µs)"),
                                       tr("Max (µs)"), tr("Load (%)"), tr("Thread")});
    table_->setToolTip(
        tr("Processing time: wall-clock time of each task's run, and the share of its period "
           "it takes at real time"));
    table_->horizontalHeader()->setSectionResizeMode(kEntryPoints, QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->setWordWrap(false);  // one line a task; the entry points' tooltip has them all

    tabs_ = new QTabWidget;
    tabs_->addTab(split, tr("Threads"));
    tabs_->addTab(table_, tr("Tasks"));
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("SchedulerMessage"));
    message_->setWordWrap(true);
    auto* refreshButton = new QPushButton(tr("Refresh"));
    connect(refreshButton, &QPushButton::clicked, this, &SchedulerPanel::refresh);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(message_, 1);
    bottom->addWidget(refreshButton);
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(0, 0, 0, 0);
    box->addWidget(tabs_, 1);
    box->addLayout(bottom);

    timer_ = new QTimer(this);
    timer_->setInterval(kReadMs);
    connect(timer_, &QTimer::timeout, this, [this] {
        if (isVisible()) refresh();
    });
}

QString SchedulerPanel::message() const { return message_->text(); }

void SchedulerPanel::showMessage(const QString& text) {
    message_->setText(text);
    message_->setStyleSheet(text.isEmpty() ? QString() : QStringLiteral("color: #b00020"));
}

void SchedulerPanel::setActive(bool active) {
    pause();
    if (!active) {
        reading_ = {};
        lanes_->clear();
        table_->setRowCount(0);
        return;
    }
    // After pause() the lanes and rows shown are kept until the first reading replaces them.
    active_ = true;
    timer_->start();
    refresh();
}

void SchedulerPanel::pause() {
    active_ = false;
    readPending_ = false;
    rereadWanted_ = false;
    timer_->stop();
    plotted_.invalidate();
    plot_->clear();  // the run it showed is gone
    showMessage({});
}

void SchedulerPanel::refresh() {
    if (!active_ || !poster_) return;
    // One read in flight; another is wanted once it is shown (it may predate a command just
    // answered). A read the worker dropped (no scenario ready) is given up after a while.
    if (readPending_ && readStarted_.elapsed() < kGiveUpMs) {
        rereadWanted_ = true;
        return;
    }
    readPending_ = true;
    readStarted_.start();
    rereadWanted_ = false;
    auto reading = std::make_shared<SchedulerReading>();
    QPointer<SchedulerPanel> self(this);
    poster_(
        [reading](Simulator& sim) {
            *reading = readScheduler(sim);
            return Result::success();
        },
        [self, reading](const Result& result) {
            if (!self) return;
            self->readPending_ = false;
            if (!result.ok || !self->active_) return;
            self->showReading(*reading);
            if (self->rereadWanted_) self->refresh();
        });
}

void SchedulerPanel::showReading(const SchedulerReading& reading) {
    reading_ = reading;
    lanes_->setReading(reading_);
    // Each plotted point redraws every series: fewer of them than readings.
    if (!plotted_.isValid() || plotted_.elapsed() >= kPlotMs) {
        plotted_.start();
        plot_->add(reading_);
    }
    fillTable();
    Q_EMIT refreshed();
}

void SchedulerPanel::fillTable() {
    const int rows = int(reading_.tasks.size());
    if (table_->rowCount() != rows) {
        table_->setRowCount(rows);
        for (int i = 0; i < rows; ++i) {
            for (int c = 0; c < kColumns; ++c) {
                auto* item = new QTableWidgetItem;
                if (c >= kLast || c == kThread || c == kRepeat) {
                    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                }
                table_->setItem(i, c, item);
            }
        }
    }
    auto set = [this](int row, int column, const QString& text) {
        QTableWidgetItem* item = table_->item(row, column);
        if (item->text() != text) item->setText(text);
    };
    for (int i = 0; i < rows; ++i) {
        const TaskReading& t = reading_.tasks[std::size_t(i)];
        const bool scheduled = t.scheduled();
        set(i, kTask, t.name);
        set(i, kThread, QString::number(t.thread));
        const QString entries = t.entryPoints.join(QStringLiteral(", "));
        set(i, kEntryPoints, entries);
        table_->item(i, kEntryPoints)->setToolTip(entries);
        set(i, kPeriod,
            !scheduled     ? tr("not scheduled")
            : t.period > 0 ? tr("%1 s").arg(secondsText(t.period))
                           : tr("once"));
        set(i, kNext, scheduled ? tr("%1 s").arg(secondsText(t.next)) : QString());
        set(i, kRepeat,
            !scheduled     ? QString()
            : t.repeat < 0 ? tr("for ever")
                           : QString::number(t.repeat));
        const bool measured = t.timing.runs > 0;
        set(i, kLast, measured ? microseconds(double(t.timing.lastNs)) : QString());
        set(i, kMean, measured ? microseconds(t.timing.meanNs()) : QString());
        set(i, kMax, measured ? microseconds(double(t.timing.maxNs)) : QString());
        // The share of wall time the task needs at real time: mean / period.
        set(i, kLoad,
            measured && scheduled && t.period > 0
                ? QString::number(100.0 * t.timing.meanNs() / double(t.period), 'f', 3)
                : QString());
    }
}

void SchedulerPanel::assign(const QString& task, int thread) {
    const TaskReading* now = reading_.task(task);
    if (thread < 0) {
        showMessage(tr("assign %1: no thread %2").arg(task).arg(thread));
        return;
    }
    SteeringCommand command;
    command.action = SteeringAction::Assign;
    command.target = task.toStdString();
    command.thread = std::size_t(thread);
    send(command, now ? QString::number(now->thread) : QString());
}

void SchedulerPanel::reschedule(const QString& task, const QString& periodAndOffset) {
    SteeringCommand command;
    std::size_t bad = 0;
    std::string why;
    if (!parseSteeringArguments(SteeringAction::Reschedule,
                                (task + QLatin1Char(' ') + periodAndOffset).toStdString(), command,
                                bad, why)) {
        showMessage(tr("reschedule %1: %2").arg(task, QString::fromStdString(why)));
        // The edited cell shows the kernel's period again, once its editor has closed.
        QTimer::singleShot(0, this, [this] { lanes_->setReading(reading_); });
        return;
    }
    const TaskReading* now = reading_.task(task);
    // What undo sends back: the period and phase the task had (none when it had no period).
    send(command, now && now->period > 0 ? now->scheduleText() : QString());
}

void SchedulerPanel::send(const SteeringCommand& command, const QString& previous) {
    if (!steering_) return;
    QPointer<SchedulerPanel> self(this);
    steering_->send(
        command, 0, SteeringController::Previous{previous, false},
        [self, command](const Result& result) {
            if (!self) return;
            self->showMessage(
                result.ok ? QString()
                          : QString::fromLatin1(steeringActionName(command.action)) +
                                QLatin1Char(' ') + QString::fromStdString(command.target) +
                                QStringLiteral(": ") + QString::fromStdString(result.message));
            self->refresh();
        });
}

}  // namespace leme::gui::scheduler
