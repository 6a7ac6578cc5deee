#pragma once
// The thermal panel as a workbench feature (issue 15): a tab beside the plots, opened for the
// scenarios that have a thermal network; a node clicked in its strip is plotted.

#include "app/gui/workbench_feature.h"

namespace leme::gui::thermal {

class ThermalPanel;

class ThermalFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit ThermalFeature(const WorkbenchContext& context);

    ThermalPanel* panel() const { return panel_; }
    QDockWidget* dock() const { return dock_; }

    void opened() override;
    void closing() override;
    void frame(const views::SimulationFrame& frame) override;
    void layoutRestored() override;

  private:
    ThermalPanel* panel_;
    QDockWidget* dock_;
};

}  // namespace leme::gui::thermal
