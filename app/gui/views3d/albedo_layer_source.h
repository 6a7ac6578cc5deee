#pragma once
// Feeds the orbit view's albedo layer (issue 8, Figs 6.47, 6.50, 6.51, 6.63) from the scenario's
// Albedo model itself: once a second while the layer is shown, a task on the simulation thread
// copies the model's grid (reflectivity, the Sun's cosine per cell) and marks the cells the
// spacecraft sees and, per sensor, those in front of its plane. A change of the grid's
// resolution reaches the layer at the next copy, which rebuilds it. The copy is a few tens of
// thousands of numbers, cheap against a step; the GUI thread only recolours.

#include <QObject>
#include <QTimer>
#include <memory>

namespace leme::views {
class OrbitView;
}

namespace leme::gui {
class SimulationWorker;
}

namespace leme::gui::views3d {

class AlbedoLayerSource : public QObject {
    Q_OBJECT
  public:
    static constexpr int kIntervalMs = 1000;
    static constexpr int kRetryMs = 5;  // while the view draws a frame
    struct LayerCopy;

    AlbedoLayerSource(SimulationWorker* worker, views::OrbitView* orbit, QObject* parent = nullptr);

    // Asks the model now (the timer asks again every kIntervalMs while the layer is shown).
    void refresh();
    int refreshes() const { return refreshes_; }
    QString lastProblem() const { return problem_; }

  Q_SIGNALS:
    void refreshed();

  private:
    void apply();

    SimulationWorker* worker_;
    views::OrbitView* orbit_;
    QTimer timer_;
    bool pending_ = false;
    std::shared_ptr<LayerCopy> unapplied_;  // copied, waiting for the view
    int refreshes_ = 0;
    QString problem_;
};

}  // namespace leme::gui::views3d
