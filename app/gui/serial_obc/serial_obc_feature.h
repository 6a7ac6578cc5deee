#pragma once
// The serial OBC panel as a workbench feature (issue 9): docked on the right, opened for the
// scenarios that have an OBC interface, whatever their saved layout says.

#include "app/gui/workbench_feature.h"

namespace leme::gui::serial_obc {

class SerialObcPanel;

class SerialObcFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit SerialObcFeature(const WorkbenchContext& context);

    SerialObcPanel* panel() const { return panel_; }

    void opened() override;
    void closing() override;
    void frame(const views::SimulationFrame& frame) override;
    void layoutRestored() override;

  private:
    SerialObcPanel* panel_;
    QDockWidget* dock_;
};

}  // namespace leme::gui::serial_obc
