#pragma once
// The scheduler panel: the scenario's tasks, their entry points, period, next run and runs left,
// and their processing time per run (last, mean, max, and the share of the period at real time:
// the base of thesis scenario 6.13), read on the simulation thread by a posted task, refreshed
// every second while shown.

#include <QWidget>
#include <functional>

#include "kernel/result.h"

class QTableWidget;
class QTimer;

namespace leme {
class Simulator;
}

namespace leme::gui::panels {

class SchedulerPanel : public QWidget {
    Q_OBJECT
  public:
    using Task = std::function<Result(Simulator&)>;
    using Answer = std::function<void(const Result&)>;
    using Poster = std::function<void(Task, Answer)>;

    explicit SchedulerPanel(Poster poster, QWidget* parent = nullptr);

    void setActive(bool active);  // a scenario is loaded
    void refresh();
    QTableWidget* table() const { return table_; }

  Q_SIGNALS:
    void refreshed();

  private:
    Poster poster_;
    QTableWidget* table_;
    QTimer* timer_;
    bool active_ = false;
};

}  // namespace leme::gui::panels
