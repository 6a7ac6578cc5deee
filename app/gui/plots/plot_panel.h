#pragma once
// One plot: time series of chosen fields (a vector gives one series per element), several series
// on one chart, fed from the frames; new points reach the chart at most five times a second, in
// one append per series (Qt Charts redraws a whole series on each change). A field added late
// starts with its past from the workbench's field history. Pause, clear, follow the data or zoom
// and pan (plot_chart_view.h), export to PNG and CSV. Fields come from the model tree's "Plot"
// action or are dragged from the tree onto the chart.

#include <QElapsedTimer>
#include <QList>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QWidget>
#include <vector>

#include "app/gui/file_chooser.h"
#include "views/simulation_frame.h"

class QAction;
class QLineSeries;
class QChart;
class QValueAxis;

namespace leme::gui {
class FieldHistory;
}

namespace leme::gui::plots {

class PlotChartView;

class PlotPanel : public QWidget {
    Q_OBJECT
  public:
    // Per series; beyond it every second point goes, so a plot shows the whole run (a plot is a
    // few hundred pixels wide: more points cost redraw time and show nothing more).
    static constexpr int kMaxPoints = 600;
    static constexpr int kFlushMs = 200;          // the chart takes the new points this often
    static constexpr double kTimeHeadroom = 1.5;  // a followed time axis ends this far ahead

    explicit PlotPanel(const FieldHistory* history = nullptr, QWidget* parent = nullptr);

    // A new scenario (or none): every series goes.
    void setFrameLayout(const views::FrameLayout* layout);
    // The same scenario opened again (a branch): the points go and the series wait for the new
    // run, kept (making the chart's series and legend markers again was most of a plot's share
    // of a branch's GUI time).
    void detachForReopen();
    // The new run's layout: true if every field plotted is in it, the series kept; false, with
    // the plot still detached, if one is not (plot the fields again).
    bool reattach(const views::FrameLayout* layout);
    // Plots field `path` (every element of a vector); false when the scenario lacks it.
    bool addField(const QString& path);
    void showFrame(const views::SimulationFrame& frame);
    void clearSeries();
    void setPaused(bool paused);
    bool isPaused() const { return paused_; }
    // Following: the axes fit the data as it comes; a zoom or pan by the user stops it.
    void setFollowing(bool following);
    bool isFollowing() const { return following_; }
    QStringList fieldPaths() const { return paths_; }
    PlotChartView* chartView() const { return view_; }
    QValueAxis* timeAxis() const { return timeAxis_; }
    QValueAxis* valueAxis() const { return valueAxis_; }

    bool exportPng(const QString& file);
    bool exportCsv(const QString& file) const;

    int seriesCount() const { return int(series_.size()); }
    int pointCount() const;  // all series together, with those not yet in the chart
    QList<QPointF> points(int series) const;

  Q_SIGNALS:
    void activated();  // the user worked with this plot: the tree's "Plot" goes here next

  protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    struct Series {
        std::size_t field;
        std::size_t element;
        QString name;
        QLineSeries* line;
        QString fieldPath;       // the field's, without the element
        QList<QPointF> pending;  // come with frames since the last flush
    };
    // The series' past from the field history, up to the last time this plot has shown.
    void showPast(Series& s);
    // The pending points into the chart, one append (or one replace when trimming) per series.
    void flush();
    void exportPngWithDialog();
    void exportCsvWithDialog();
    void fitAxes();
    void widenRange(double t, double v);

    const FieldHistory* history_;
    const views::FrameLayout* layout_ = nullptr;
    QStringList paths_;
    static constexpr std::size_t kLegendFullNames = 4;  // more elements: "[i]" in the legend
    QStringList titles_;  // the fields whose elements the legend calls "[i]"
    QChart* chart_;
    PlotChartView* view_;
    QValueAxis* timeAxis_;
    QValueAxis* valueAxis_;
    QAction* pause_;
    QAction* follow_;
    std::vector<Series> series_;
    std::uint64_t lastSerial_ = 0;
    double minValue_ = 0.0;
    double maxValue_ = 0.0;
    double firstTime_ = 0.0;
    bool empty_ = true;
    double lastTime_ = 0.0;
    bool paused_ = false;
    QElapsedTimer flushed_;
    QTimer trailing_;          // the last points of a burst are flushed too
    FileChooser files_{this};  // the exports' choices
    bool following_ = true;
    bool axesFitted_ = false;  // false: the next fit sets both axes to the data
};

}  // namespace leme::gui::plots
