#pragma once
// The script dock as a workbench feature (issue 16, thesis 6.10): the scenario's Python models
// open in an editor; Save writes the file and reloads it into the running simulation through the
// one steering path (`reload INSTANCE`, journaled with the code's hash); an error is marked at
// its line.

#include "app/gui/workbench_feature.h"

namespace leme::gui::scripts {

class ScriptsPanel;

class ScriptsFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit ScriptsFeature(const WorkbenchContext& context);

    ScriptsPanel* panel() const { return panel_; }
    QDockWidget* dock() const { return dock_; }

    void opened() override;
    void closing() override;
    void layoutRestored() override;

  private:
    void reload(const QString& instance);
    void showIfBoth();
    ScriptsPanel* panel_;
    QDockWidget* dock_;
    bool scriptsFound_ = false;    // the open scenario has a model with code to edit
    bool layoutRestored_ = false;  // the window's layout for it is in place
};

}  // namespace leme::gui::scripts
