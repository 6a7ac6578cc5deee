#pragma once
// The scheduler panel: the scenario's tasks, their entry points, period, next run and runs left,
// and their processing time per run (last, mean, max, and the share of the period at real time:
// the base of thesis scenario 6.13), read on the simulation thread by a posted task, refreshed
// every second while shown. A row's context menu reschedules its task (thesis 6.12) with the
// journal's `reschedule` command, sent as any steering command.

#include <QWidget>
#include <functional>

#include "kernel/result.h"
#include "views/command_sender.h"

class QTableWidget;
class QTimer;

namespace leme {
class Simulator;
}

namespace leme::gui::scheduler {

class SchedulerPanel : public QWidget {
    Q_OBJECT
  public:
    using Task = std::function<Result(Simulator&)>;
    using Answer = std::function<void(const Result&)>;
    using Poster = std::function<void(Task, Answer)>;

    SchedulerPanel(Poster poster, views::CommandSender* sender, QWidget* parent = nullptr);

    void setActive(bool active);  // a scenario is loaded
    void refresh();
    QTableWidget* table() const { return table_; }
    // Sends `reschedule TASK <periodAndOffset>`; a refusal is shown in a message box.
    void reschedule(const QString& task, const QString& periodAndOffset);

  Q_SIGNALS:
    void refreshed();

  private:
    void showContextMenu(const QPoint& position);

    Poster poster_;
    views::CommandSender* sender_;
    QTableWidget* table_;
    QTimer* timer_;
    bool active_ = false;
};

}  // namespace leme::gui::scheduler
