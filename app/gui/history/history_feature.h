#pragma once
// The history tree as a workbench feature (issue 5): the session controller (record, open, play
// back, branch) and its dock tabbed with the plots. The window drives it from the File menu.

#include "app/gui/workbench_feature.h"

namespace leme::gui {

class HistoryPanel;
class SessionController;

class HistoryFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit HistoryFeature(const WorkbenchContext& context);

    SessionController* sessions() const { return sessions_; }
    HistoryPanel* panel() const { return panel_; }
    QDockWidget* dock() const { return dock_; }

  private:
    SessionController* sessions_;
    HistoryPanel* panel_;
    QDockWidget* dock_;
};

}  // namespace leme::gui
