#pragma once
// The thermal panel (thesis Fig 6.56): every thermal network of the scenario, found by its
// fields rather than by instance names: a network of many nodes (`*.Thermal_Y_Temperature`,
// N > 1) as a false-colour strip with its colour scale, a one-node network as a coloured disc
// with its temperature, and each heater's state (`*.Heater_Y_On`). A click on a strip plots
// that node. It draws from the frames, so it follows the run and a played-back session alike.

#include <QString>
#include <QWidget>
#include <vector>

#include "views/simulation_frame.h"

namespace leme::gui::thermal {

class ThermalPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ThermalPanel(QWidget* parent = nullptr);

    void setFrameLayout(const views::FrameLayout* layout);
    void showFrame(const views::SimulationFrame& frame);
    // Whether the scenario has anything thermal to show.
    bool hasNetworks() const { return !networks_.empty(); }

    struct Network {
        QString path;  // "Bar.Thermal_Y_Temperature"
        std::size_t field = 0;
        std::vector<double> kelvin;  // the newest frame's temperatures
    };
    struct Heater {
        QString path;
        std::size_t field = 0;
        bool on = false;
    };
    const std::vector<Network>& networks() const { return networks_; }
    const std::vector<Heater>& heaters() const { return heaters_; }
    // The node under a point of the panel, as "Path[k]", or empty.
    QString nodeAt(const QPoint& point) const;

  Q_SIGNALS:
    void plotRequested(const QString& path);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    QSize sizeHint() const override { return {420, 240}; }

  private:
    QRect stripRect(std::size_t row) const;  // a strip, or a disc's square, by row
    const views::FrameLayout* layout_ = nullptr;
    std::vector<Network> networks_;
    std::vector<Heater> heaters_;
    bool haveFrame_ = false;
};

}  // namespace leme::gui::thermal
