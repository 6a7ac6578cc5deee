#pragma once
// The main window's bound widgets: "Bind widget…" opens the linkage dialog, each binding lives in
// its own dock (listed in View > Bound widgets), and the bindings of a scenario are saved with
// its layout (layout_store.h: the user's, else the scenario's workbench.ini) and restored when it
// opens again.

#include <QObject>
#include <QString>
#include <vector>

#include "app/gui/binding/field_binding.h"
#include "widgets/widget_factory.h"

class QDockWidget;
class QMainWindow;
class QMenu;

namespace leme::gui {
class LayoutStore;
class SimulationWorker;
}  // namespace leme::gui

namespace leme::gui::binding {

class BindingManager : public QObject {
    Q_OBJECT
  public:
    BindingManager(QMainWindow& window, SimulationWorker& worker, SteeringController& steering);
    ~BindingManager() override;

    const widgets::WidgetFactory& factory() const { return factory_; }
    // Opens the linkage dialog; OK binds and docks the widget (a refusal is shown).
    void showDialog();
    // Binds and docks; nullptr with *reason when refused.
    FieldBinding* bind(const BindingSpec& spec, QString* reason = nullptr);
    const std::vector<FieldBinding*>& bindings() const { return bindings_; }
    QDockWidget* dockOf(const FieldBinding* binding) const;

    // Makes the open scenario's saved bindings again, each in its dock (BindingDock1, 2, ... in
    // their order), before the window restores its dock state; then that of older layouts.
    void restore();
    void restoreDockState();
    // The same scenario opens again: the bindings go, their docks and widgets stay (unbound)
    // for rebind(), which binds each widget again to the new run. False, and every binding
    // gone, when one no longer binds; restore() then makes them again from the saved layout.
    // dropDetached(): the load failed, the docks go too. (Another scenario's load clears the
    // bindings when the open one closes.)
    void detach();
    bool rebind();
    void dropDetached();

    // The menu that lists the binding docks (View > Bound widgets).
    void setMenu(QMenu* menu);
    // Saves the bindings and the dock state now, in `store` when the window's layout goes there
    // too (one write of the settings file).
    void save() const;
    void save(const LayoutStore& store) const;

  Q_SIGNALS:
    // A saved binding that could not be made again (its field is gone, a number is not one).
    void restoreRefused(const QString& message);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void saveBindings() const;
    void saveBindings(const LayoutStore& store) const;
    void saveState() const;
    void saveState(const LayoutStore& store) const;
    void forget(QDockWidget* dock);  // the dock was closed: its binding goes
    void clear();

    QMainWindow& window_;
    SimulationWorker& worker_;
    SteeringController& steering_;
    widgets::WidgetFactory factory_;
    std::vector<FieldBinding*> bindings_;
    std::vector<QDockWidget*> docks_;
    // Between detach() and rebind(): each dock with what its widget was bound to.
    struct Kept {
        QDockWidget* dock;
        QWidget* widget;  // in the dock
        BindingSpec spec;
    };
    std::vector<Kept> kept_;
    bool keepOnClose_ = false;  // detach() came first: the scenario's closing keeps the docks
    QString scenario_;
    QMenu* menu_ = nullptr;
    bool clearing_ = false;
    bool restoring_ = false;  // restore() writes the list once, after the last bind
    int nextDock_ = 1;
};

}  // namespace leme::gui::binding
