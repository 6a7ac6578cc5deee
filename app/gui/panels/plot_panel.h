#pragma once
// The plots dock: time series of chosen fields (a vector gives one series per element), several
// series on one chart, fed from the frames (so at most 60 replots a second); pause, clear, export
// to PNG and CSV. Fields come from the model tree's "Plot" action.

#include <QString>
#include <QWidget>
#include <vector>

#include "views/simulation_frame.h"

class QAction;
class QLineSeries;
class QChart;
class QChartView;
class QValueAxis;

namespace leme::gui::panels {

class PlotPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kMaxPoints = 20000;  // per series; older points are dropped

    explicit PlotPanel(QWidget* parent = nullptr);

    // A new scenario (or none): every series goes.
    void setFrameLayout(const views::FrameLayout* layout);
    // Plots field `path` (every element of a vector); false when the scenario lacks it.
    bool addField(const QString& path);
    void showFrame(const views::SimulationFrame& frame);
    void clearSeries();
    void setPaused(bool paused);
    bool isPaused() const { return paused_; }

    bool exportPng(const QString& file);
    bool exportCsv(const QString& file) const;

    int seriesCount() const { return int(series_.size()); }
    int pointCount() const;  // all series together

  private:
    struct Series {
        std::size_t field;
        std::size_t element;
        QString name;
        QLineSeries* line;
    };
    void exportPngWithDialog();
    void exportCsvWithDialog();

    const views::FrameLayout* layout_ = nullptr;
    QChart* chart_;
    QChartView* view_;
    QValueAxis* timeAxis_;
    QValueAxis* valueAxis_;
    QAction* pause_;
    std::vector<Series> series_;
    std::uint64_t lastSerial_ = 0;
    double minValue_ = 0.0;
    double maxValue_ = 0.0;
    double firstTime_ = 0.0;
    bool empty_ = true;
    bool paused_ = false;
};

}  // namespace leme::gui::panels
