#pragma once
// The main window's bound widgets: "Bind widget…" opens the linkage dialog, each binding lives in
// its own dock, and the bindings of a scenario are saved with its layout (QSettings) and restored
// when it opens again.

#include <QObject>
#include <QString>
#include <vector>

#include "app/gui/binding/field_binding.h"
#include "widgets/widget_factory.h"

class QDockWidget;
class QMainWindow;

namespace leme::gui {
class SimulationWorker;
}

namespace leme::gui::binding {

class BindingManager : public QObject {
    Q_OBJECT
  public:
    BindingManager(QMainWindow& window, SimulationWorker& worker);
    ~BindingManager() override;

    const widgets::WidgetFactory& factory() const { return factory_; }
    // Opens the linkage dialog; OK binds and docks the widget (a refusal is shown).
    void showDialog();
    // Binds and docks; nullptr with *reason when refused.
    FieldBinding* bind(const BindingSpec& spec, QString* reason = nullptr);
    const std::vector<FieldBinding*>& bindings() const { return bindings_; }
    QDockWidget* dockOf(const FieldBinding* binding) const;

    // Settings key of the open scenario ("bindings/<hash>").
    QString settingsKey() const { return key_; }

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void onLoaded(bool ok);
    void saveBindings() const;
    void saveState() const;
    void clear();

    QMainWindow& window_;
    SimulationWorker& worker_;
    widgets::WidgetFactory factory_;
    std::vector<FieldBinding*> bindings_;
    std::vector<QDockWidget*> docks_;
    QString key_;
    bool clearing_ = false;
    int nextDock_ = 1;
};

}  // namespace leme::gui::binding
