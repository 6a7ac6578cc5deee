#pragma once
// The plots as a workbench feature: the "Plots" dock and those made by View > New plot, fed from
// the frames and the field history; a field anyone asks to plot (the model tree, the thermal
// strip) goes to the plot the user worked with last. Which fields each plot shows is part of the
// scenario's layout.

#include <QVariantList>

#include "app/gui/workbench_feature.h"

namespace leme::gui::plots {

class PlotDocks;
class PlotPanel;

class PlotsFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit PlotsFeature(const WorkbenchContext& context);

    PlotDocks* docks() const { return docks_; }
    PlotPanel* first() const;

    QList<QAction*> viewActions() const override;
    void opened() override;
    void closing() override;
    void reopening() override;
    bool reopened() override;
    void frame(const views::SimulationFrame& frame) override;
    void saveLayout(const LayoutStore& store) const override;
    void restoreLayout(const LayoutStore& store) override;

  private:
    PlotDocks* docks_;
    QVariantList reopenFields_;  // each plot's fields, from reopening() to reopened()
};

}  // namespace leme::gui::plots
