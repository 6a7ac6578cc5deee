#include "app/gui/binding/bindings_feature.h"

#include <QAction>
#include <QMainWindow>
#include <QMenu>

#include "app/gui/binding/binding_manager.h"

namespace leme::gui::binding {

BindingsFeature::BindingsFeature(const WorkbenchContext& context) : WorkbenchFeature(context) {
    manager_ = new BindingManager(*window(), *worker(), *context.steering);
    bind_ = new QAction(tr("&Bind widget…"), this);
    bind_->setEnabled(false);
    connect(bind_, &QAction::triggered, manager_, &BindingManager::showDialog);
    connect(bus(), &WorkbenchBus::bindRequested, manager_,
            [this](const QString&) { manager_->showDialog(); });
    menu_ = new QMenu(tr("&Bound widgets"), window());
    manager_->setMenu(menu_);
    connect(manager_, &BindingManager::restoreRefused, bus(), &WorkbenchBus::layoutProblem);
}

QList<QAction*> BindingsFeature::viewActions() const { return {menu_->menuAction()}; }

void BindingsFeature::opened() { bind_->setEnabled(true); }

void BindingsFeature::closing() {
    bind_->setEnabled(false);
    manager_->dropDetached();  // after reopening(): the load failed
}

void BindingsFeature::reopening() {
    bind_->setEnabled(false);
    manager_->detach();
}

bool BindingsFeature::reopened() { return manager_->rebind(); }

// The manager keeps its own keys of the same store (bindings/list, bindings/state).
void BindingsFeature::saveLayout(const LayoutStore& store) const { manager_->save(store); }

void BindingsFeature::restoreLayout(const LayoutStore&) { manager_->restore(); }

void BindingsFeature::layoutRestored() { manager_->restoreDockState(); }

void BindingsFeature::layoutReset() { manager_->save(); }

}  // namespace leme::gui::binding
