#pragma once
// The scheduler's live plot (thesis Figs 6.61-6.62): against simulation time, the wall time of an
// instant and each thread's busy time in it, and beside it each task's processing time, in ms.
// Each point is the mean over the instants since the previous point (the panel adds one a
// second), so it stands for every instant between them rather than for one drawn at random.
// Qt Charts recomputes every series at each axis change: the axes only grow, with headroom,
// and a series keeps at most kMaxPoints (every second point goes beyond).

#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <cstdint>
#include <vector>

#include "kernel/sim_time.h"

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace leme {
struct TaskTiming;
}

namespace leme::gui::scheduler {

struct SchedulerReading;

class SchedulerPlot : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kMaxPoints = 600;
    static constexpr double kHeadroom = 1.25;

    explicit SchedulerPlot(QWidget* parent = nullptr);

    void add(const SchedulerReading& reading);
    // The run shown is gone (another scenario, a branch): the points go, and the series the
    // next reading does not name.
    void clear();

    QChart* cycleChart() const { return cycle_.chart; }
    QChart* taskChart() const { return tasks_.chart; }
    // A series' points by its name ("Whole instant", "Thread 1", a task's name); empty if none.
    QList<QPointF> points(const QString& series) const;

  private:
    struct Line {
        QString name;
        QLineSeries* series = nullptr;
        std::uint64_t runs = 0;  // the totals at the previous reading
        std::int64_t totalNs = 0;
        bool named = true;  // by the readings since the last clear()
    };
    struct Chart {
        QChart* chart = nullptr;
        QChartView* view = nullptr;
        QValueAxis* time = nullptr;
        QValueAxis* value = nullptr;
        std::vector<Line> lines;
        double maxValue = 0.0;
    };
    static Chart makeChart(const QString& title, QWidget* parent);
    static Line& lineOf(Chart& chart, const QString& name);
    // Appends the mean since the last reading, if the line ran since.
    void sample(Chart& chart, Line& line, const TaskTiming& timing, double t, bool draw);
    void fitTime(Chart& chart, double t);
    static void removeUnnamedLines(Chart& chart);

    Chart cycle_;
    Chart tasks_;
    double firstTime_ = -1.0;  // < 0: no point yet
    double lastTime_ = 0.0;
};

}  // namespace leme::gui::scheduler
