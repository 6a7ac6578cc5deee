#include "app/gui/scheduler/scheduler_plot.h"

#include <QChart>
#include <QChartView>
#include <QFont>
#include <QLineSeries>
#include <QPainter>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

#include "app/gui/scheduler/scheduler_reading.h"
#include "app/gui/series_pen.h"

namespace leme::gui::scheduler {

namespace {
constexpr double kMinTimeSpan = 10.0;  // s: the first axis is not a few tenths wide
constexpr double kMsPerNs = 1e-6;
}  // namespace

SchedulerPlot::SchedulerPlot(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("SchedulerPlot"));
    cycle_ = makeChart(tr("Cycle time per thread (ms)"), this);
    tasks_ = makeChart(tr("Processing time per task (ms)"), this);
    auto* box = new QVBoxLayout(this);  // one above the other: a bottom dock is wide
    box->setContentsMargins(0, 0, 0, 0);
    box->addWidget(cycle_.view, 1);
    box->addWidget(tasks_.view, 1);
}

SchedulerPlot::Chart SchedulerPlot::makeChart(const QString& title, QWidget* parent) {
    Chart c;
    c.chart = new QChart;
    c.chart->setTitle(title);
    c.chart->legend()->setAlignment(Qt::AlignRight);
    QFont small = c.chart->legend()->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    c.chart->legend()->setFont(small);
    c.chart->setMargins(QMargins(2, 2, 2, 2));
    c.time = new QValueAxis;
    c.time->setTitleText(tr("Simulation time (s)"));
    c.time->setLabelFormat(QStringLiteral("%.0f"));
    c.time->setTickCount(5);
    c.value = new QValueAxis;
    c.value->setLabelFormat(QStringLiteral("%.3g"));
    c.value->setTickCount(5);
    c.chart->addAxis(c.time, Qt::AlignBottom);
    c.chart->addAxis(c.value, Qt::AlignLeft);
    c.time->setRange(0.0, kMinTimeSpan);
    c.value->setRange(0.0, 1.0);
    c.view = new QChartView(c.chart, parent);
    c.view->setRenderHint(QPainter::Antialiasing, false);
    c.view->setMinimumSize(240, 140);
    return c;
}

SchedulerPlot::Line& SchedulerPlot::lineOf(Chart& chart, const QString& name) {
    for (Line& line : chart.lines) {
        if (line.name == name) {
            line.named = true;
            return line;
        }
    }
    Line line;
    line.name = name;
    line.series = new QLineSeries;
    line.series->setName(name);
    chart.chart->addSeries(line.series);
    line.series->setPen(seriesPen(chart.lines.size()));
    line.series->attachAxis(chart.time);
    line.series->attachAxis(chart.value);
    chart.lines.push_back(line);
    return chart.lines.back();
}

void SchedulerPlot::clear() {
    // The series stay, emptied, for the next reading to name again: a branch has the same tasks,
    // and making each series again (its chart item and legend marker) took 13 ms of a branch's
    // GUI thread (leme-soak). A series the next reading does not name goes then.
    for (Chart* c : {&cycle_, &tasks_}) {
        for (Line& line : c->lines) {
            line.series->clear();
            line.runs = 0;
            line.totalNs = 0;
            line.named = false;
        }
        c->maxValue = 0.0;
        c->time->setRange(0.0, kMinTimeSpan);
        c->value->setRange(0.0, 1.0);
    }
    firstTime_ = -1.0;
    lastTime_ = 0.0;
}

void SchedulerPlot::sample(Chart& chart, Line& line, const TaskTiming& timing, double t,
                           bool draw) {
    // Fewer runs than before: the measurements started again (a reload, another scenario).
    const bool restarted = timing.runs < line.runs;
    const std::uint64_t runs = restarted ? timing.runs : timing.runs - line.runs;
    const std::int64_t totalNs = restarted ? timing.totalNs : timing.totalNs - line.totalNs;
    line.runs = timing.runs;
    line.totalNs = timing.totalNs;
    if (runs == 0 || !draw) return;
    const double ms = double(totalNs) / double(runs) * kMsPerNs;
    if (line.series->count() >= kMaxPoints) {
        QList<QPointF> kept;
        const QList<QPointF> all = line.series->points();
        for (qsizetype i = 0; i < all.size(); i += 2) kept.append(all[i]);
        line.series->replace(kept);
    }
    line.series->append(t, ms);
    if (ms > chart.maxValue) {
        chart.maxValue = ms;
        if (ms > chart.value->max()) chart.value->setRange(0.0, ms * kHeadroom);
    }
}

void SchedulerPlot::removeUnnamedLines(Chart& chart) {
    const auto removed = std::erase_if(chart.lines, [&chart](const Line& line) {
        if (line.named) return false;
        chart.chart->removeSeries(line.series);
        delete line.series;
        return true;
    });
    if (removed == 0) return;
    // Coloured by place, as when made: a series made later would take a colour still in use.
    for (std::size_t i = 0; i < chart.lines.size(); ++i)
        chart.lines[i].series->setPen(seriesPen(i));
}

void SchedulerPlot::fitTime(Chart& chart, double t) {
    if (t <= chart.time->max() && firstTime_ >= chart.time->min()) return;
    const double span = std::max(kMinTimeSpan, (t - firstTime_) * kHeadroom);
    chart.time->setRange(firstTime_, firstTime_ + span);
}

void SchedulerPlot::add(const SchedulerReading& reading) {
    const double t = nanosecondsToSeconds(reading.simulationTime);
    if (firstTime_ >= 0.0 && t < lastTime_) clear();  // the past was rewritten (restore, branch)
    if (firstTime_ >= 0.0 && t == lastTime_) return;  // held: nothing new
    // The first reading only sets where the means start from.
    const bool draw = firstTime_ >= 0.0;
    if (!draw) firstTime_ = t;
    lastTime_ = t;
    sample(cycle_, lineOf(cycle_, tr("Whole instant")), reading.instant, t, draw);
    for (std::size_t k = 0; k < reading.threads.size(); ++k) {
        sample(cycle_, lineOf(cycle_, tr("Thread %1").arg(k)), reading.threads[k], t, draw);
    }
    for (const TaskReading& task : reading.tasks) {
        sample(tasks_, lineOf(tasks_, task.name), task.timing, t, draw);
    }
    if (!draw) {  // the first reading of a run names its series: the others go
        removeUnnamedLines(cycle_);
        removeUnnamedLines(tasks_);
        return;
    }
    fitTime(cycle_, t);
    fitTime(tasks_, t);
}

QList<QPointF> SchedulerPlot::points(const QString& series) const {
    for (const Chart* c : {&cycle_, &tasks_}) {
        for (const Line& line : c->lines) {
            if (line.name == series) return line.series->points();
        }
    }
    return {};
}

}  // namespace leme::gui::scheduler
