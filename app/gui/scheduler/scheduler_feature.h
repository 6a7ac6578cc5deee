#pragma once
// The scheduler as a workbench feature: the tasks with their periods, offsets and processing
// times in a dock tabbed with the plots, and Reschedule… through the one steering path.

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

  private:
    SchedulerPanel* panel_;
};

}  // namespace leme::gui::scheduler
