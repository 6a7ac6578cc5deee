#include "app/gui/binding/binding_manager.h"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <algorithm>
#include <utility>

#include "app/gui/binding/linkage_dialog.h"
#include "app/gui/layout_store.h"
#include "app/gui/scrolling_dock_content.h"
#include "app/gui/simulation_worker.h"

namespace leme::gui::binding {

BindingManager::BindingManager(QMainWindow& window, SimulationWorker& worker,
                               SteeringController& steering)
    : QObject(&window),
      window_(window),
      worker_(worker),
      steering_(steering),
      factory_(widgets::WidgetFactory::withBuiltinWidgets()) {
    connect(&worker_, &SimulationWorker::closed, this, [this] {
        saveState();
        if (!std::exchange(keepOnClose_, false)) clear();
    });
    window_.installEventFilter(this);
}

BindingManager::~BindingManager() { clearing_ = true; }

bool BindingManager::eventFilter(QObject* watched, QEvent* event) {
    if (watched == &window_ && event->type() == QEvent::Close) saveState();
    return QObject::eventFilter(watched, event);
}

void BindingManager::showDialog() {
    const Simulator* sim = worker_.simulator();
    if (!sim) return;
    LinkageDialog dialog(*sim, factory_, &window_);
    if (dialog.exec() != QDialog::Accepted) return;
    QString reason;
    if (!bind(dialog.spec(), &reason)) {
        QMessageBox::warning(&window_, tr("Bind widget"),
                             tr("The widget could not be bound: %1").arg(reason));
    }
}

FieldBinding* BindingManager::bind(const BindingSpec& spec, QString* reason) {
    auto* dock = new QDockWidget(&window_);
    FieldBinding* binding =
        FieldBinding::create(worker_, steering_, factory_, spec, dock, reason, this);
    if (!binding) {
        delete dock;
        return nullptr;
    }
    dock->setWindowTitle(
        tr("%1 — %2%3")
            .arg(spec.fieldPath, spec.widgetType, spec.force ? tr(" (force)") : QString()));
    dock->setObjectName(QStringLiteral("BindingDock%1").arg(nextDock_++));
    dock->setWidget(scrollingDockContent(binding->widget()));
    dock->setAttribute(Qt::WA_DeleteOnClose);
    window_.addDockWidget(Qt::RightDockWidgetArea, dock);
    if (menu_) menu_->addAction(dock->toggleViewAction());
    bindings_.push_back(binding);
    docks_.push_back(dock);
    connect(dock, &QObject::destroyed, this, [this, dock] { forget(dock); });
    saveBindings();
    if (menu_) menu_->setEnabled(true);
    return binding;
}

void BindingManager::forget(QDockWidget* dock) {
    if (clearing_) return;
    std::erase_if(kept_, [dock](const Kept& kept) { return kept.dock == dock; });
    const auto at = std::find(docks_.begin(), docks_.end(), dock);
    if (at == docks_.end()) return;
    const auto binding = bindings_.begin() + (at - docks_.begin());
    delete *binding;
    bindings_.erase(binding);
    docks_.erase(at);
    saveBindings();
    if (menu_) menu_->setEnabled(!docks_.empty());
}

void BindingManager::detach() {
    for (std::size_t i = 0; i < docks_.size(); ++i) {
        kept_.push_back({docks_[i], bindings_[i]->widget(), bindings_[i]->spec()});
        delete bindings_[i];  // its widget stays, in its dock
    }
    docks_.clear();
    bindings_.clear();
    keepOnClose_ = true;
}

bool BindingManager::rebind() {
    std::vector<Kept> kept = std::move(kept_);
    kept_.clear();
    for (std::size_t i = 0; i < kept.size(); ++i) {
        QString reason;
        FieldBinding* binding = FieldBinding::rebind(worker_, steering_, factory_, kept[i].spec,
                                                     kept[i].widget, &reason, this);
        if (!binding) {
            kept_.assign(kept.begin() + std::ptrdiff_t(i), kept.end());
            clear();
            return false;
        }
        bindings_.push_back(binding);
        docks_.push_back(kept[i].dock);
    }
    scenario_ = worker_.scenario();
    return true;
}

QDockWidget* BindingManager::dockOf(const FieldBinding* binding) const {
    const auto at = std::find(bindings_.begin(), bindings_.end(), binding);
    return at == bindings_.end() ? nullptr
                                 : docks_[static_cast<std::size_t>(at - bindings_.begin())];
}

void BindingManager::restore() {
    clear();
    scenario_ = worker_.scenario();
    const LayoutStore store(scenario_);
    const QList<QVariantMap> saved = store.records(QStringLiteral("bindings/list"));
    nextDock_ = 1;
    restoring_ = true;
    for (const QVariantMap& item : saved) {
        QString reason;
        const BindingSpec spec = BindingSpec::fromVariant(item);
        if (!bind(spec, &reason)) {
            Q_EMIT restoreRefused(tr("[bindings]: %1 on %2 not restored: %3")
                                      .arg(spec.widgetType, spec.fieldPath, reason));
        }
    }
    restoring_ = false;
    saveBindings();  // drops what no longer binds
    // Closing a binding's dock removes the binding, so every binding left is shown.
    for (QDockWidget* dock : docks_) dock->show();
    if (menu_) menu_->setEnabled(!docks_.empty());
}

void BindingManager::restoreDockState() {
    // Layouts saved before the window's state held the binding docks kept them apart.
    const QByteArray state =
        LayoutStore(scenario_).value(QStringLiteral("bindings/state")).toByteArray();
    if (!docks_.empty() && !state.isEmpty()) window_.restoreState(state);
    for (QDockWidget* dock : docks_) dock->show();
}

void BindingManager::save() const { save(LayoutStore(scenario_)); }

void BindingManager::save(const LayoutStore& store) const {
    saveBindings(store);
    saveState(store);
}

void BindingManager::saveBindings() const { saveBindings(LayoutStore(scenario_)); }

void BindingManager::saveBindings(const LayoutStore& store) const {
    // Each write rewrites the settings file: a restore of N bindings writes it once, not N times.
    if (scenario_.isEmpty() || restoring_) return;
    QList<QVariantMap> list;
    for (const FieldBinding* b : bindings_) list << b->spec().toVariant();
    store.setRecords(QStringLiteral("bindings/list"), list);
}

void BindingManager::saveState() const { saveState(LayoutStore(scenario_)); }

void BindingManager::saveState(const LayoutStore& store) const {
    if (scenario_.isEmpty()) return;
    store.setValue(QStringLiteral("bindings/state"), window_.saveState());
}

void BindingManager::setMenu(QMenu* menu) {
    menu_ = menu;
    menu_->setEnabled(!docks_.empty());
}

void BindingManager::dropDetached() {
    clearing_ = true;
    for (const Kept& kept : kept_) delete kept.dock;
    kept_.clear();
    clearing_ = false;
}

void BindingManager::clear() {
    clearing_ = true;
    for (QDockWidget* dock : docks_) delete dock;  // the widget goes with it, the binding after
    for (FieldBinding* b : bindings_) delete b;
    for (const Kept& kept : kept_) delete kept.dock;
    docks_.clear();
    bindings_.clear();
    kept_.clear();
    clearing_ = false;
    if (menu_) menu_->setEnabled(false);
}

}  // namespace leme::gui::binding
