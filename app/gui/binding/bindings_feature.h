#pragma once
// Bound widgets as a workbench feature (issue 7): Simulation > Bind widget… and the model tree's
// "Bind widget" open the linkage dialog; View > Bound widgets lists their docks. The bindings
// themselves, saved and restored with the scenario's layout, are the BindingManager's.

#include "app/gui/workbench_feature.h"

class QMenu;

namespace leme::gui::binding {

class BindingManager;

class BindingsFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit BindingsFeature(const WorkbenchContext& context);

    BindingManager* manager() const { return manager_; }

    QList<QAction*> simulationActions() const override { return {bind_}; }
    QList<QAction*> viewActions() const override;
    void opened() override;
    void closing() override;
    void reopening() override;
    bool reopened() override;
    void saveLayout(const LayoutStore& store) const override;
    void restoreLayout(const LayoutStore& store) override;
    void layoutRestored() override;
    // The bound widgets on screen stay the user's when the rest of the layout is reset.
    void layoutReset() override;

  private:
    BindingManager* manager_;
    QAction* bind_;
    QMenu* menu_;
};

}  // namespace leme::gui::binding
