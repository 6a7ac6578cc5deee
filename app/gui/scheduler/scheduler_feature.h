#pragma once
// The scheduler as a workbench feature: the scheduler panel (threads as lanes, tasks moved and
// rescheduled through the one steering path, the live plot of their times) in a dock tabbed
// with the plots; it reads the scheduler only while a scenario is open.

#include "app/gui/workbench_feature.h"

namespace leme::gui::scheduler {

class SchedulerPanel;

class SchedulerFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit SchedulerFeature(const WorkbenchContext& context);

    SchedulerPanel* panel() const { return panel_; }

    void opened() override;
    void closing() override;
    void reopening() override;

  private:
    SchedulerPanel* panel_;
};

}  // namespace leme::gui::scheduler
