#pragma once
// Breakpoints as a workbench feature: Simulation > Breakpoints… (Ctrl+B) opens the dialog, the
// model tree's "Add breakpoint" asks for a rule on the field, and a hit is shown in the dialog.

#include "app/gui/workbench_feature.h"

namespace leme::gui::breakpoints {

class BreakpointsDialog;

class BreakpointsFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit BreakpointsFeature(const WorkbenchContext& context);

    BreakpointsDialog* dialog() const { return dialog_; }
    QAction* showAction() const { return show_; }

    QList<QAction*> simulationActions() const override { return {show_}; }
    void opened() override;
    void closing() override;
    void breakpointHit(const QString& message) override;

  private:
    // A rule on `path`, suggested from its value now, asked of the user and added.
    void ask(const QString& path, const QString& value);

    BreakpointsDialog* dialog_;
    QAction* show_;
};

}  // namespace leme::gui::breakpoints
