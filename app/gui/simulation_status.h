#pragma once
// The status bar's view of the run: simulation time (seconds and UTC epoch), what the loop is
// doing and at which pace, the speed actually achieved (× real time, from the frames' times over
// the last second of wall time), and the overruns.

#include <QElapsedTimer>
#include <QWidget>
#include <deque>

#include "kernel/calendar.h"
#include "kernel/simulator.h"
#include "views/simulation_frame.h"
#include "widgets/readout_label.h"

namespace leme::gui {

class SimulationStatus : public QWidget {
    Q_OBJECT
  public:
    explicit SimulationStatus(QWidget* parent = nullptr);

    void showFrame(const views::SimulationFrame& frame, TaiNanoseconds epoch);
    void showState(SimulatorState state, const Speed& speed);
    void reset();
    double achievedSpeed() const { return achieved_; }

    QLabel* timeLabel() const { return time_; }
    QLabel* modeLabel() const { return mode_; }
    QLabel* speedLabel() const { return speed_; }
    QLabel* overrunsLabel() const { return overruns_; }

  private:
    struct Sample {
        qint64 wallMs;
        Nanoseconds simulation;
    };
    // Readouts: their texts change at every frame without laying out the window again.
    widgets::ReadoutLabel* time_;
    widgets::ReadoutLabel* mode_;
    widgets::ReadoutLabel* speed_;
    widgets::ReadoutLabel* overruns_;
    QElapsedTimer wall_;
    std::deque<Sample> samples_;
    double achieved_ = 0.0;
};

}  // namespace leme::gui
