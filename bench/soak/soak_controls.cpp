// The scripted user on the workbench's controls: docks shown and hidden, widgets bound, nudged
// and unbound, plots, run/hold/step and the pace.

#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QMetaMethod>
#include <QMetaProperty>
#include <cmath>

#include "app/gui/binding/binding_manager.h"
#include "app/gui/binding/field_binding.h"
#include "app/gui/plots/plot_docks.h"
#include "app/gui/plots/plot_panel.h"
#include "app/gui/plots/plots_feature.h"
#include "app/gui/simulation_worker.h"
#include "bench/soak/soak.h"
#include "views/model_tree_panel.h"

using namespace leme::gui;

namespace leme::soak {

// View > (a dock): shown or hidden through its toggle action, as the View menu does.
void Soak::toggleDock() {
    std::vector<QDockWidget*> docks;
    for (QDockWidget* dock : window_.findChildren<QDockWidget*>()) {
        const QString name = dock->objectName();
        if (name.startsWith(QLatin1String("BindingDock"))) continue;  // unbinding is bindWidget's
        if (!options_.with3d &&
            (name == QLatin1String("AttitudeDock") || name == QLatin1String("OrbitDock")))
            continue;  // showing a 3D dock loads its scene and costs CPU: --with-3d
        docks.push_back(dock);
    }
    if (docks.empty()) return count("dock", "none");
    QDockWidget* dock = any(docks);
    const bool wasVisible = dock->isVisible();
    dock->toggleViewAction()->trigger();
    if (!wasVisible) dock->raise();
    count("dock", wasVisible ? "hide" : "show");
}

// Simulation > Bind widget… (the linkage dialog's OK: BindingManager::bind with its spec), or a
// bound widget's dock closed (which unbinds it).
void Soak::bindWidget() {
    binding::BindingManager* manager = window_.bindings();
    const auto& bindings = manager->bindings();
    if (!bindings.empty() && (int(bindings.size()) >= kMaxBindings || chance(0.4))) {
        const binding::FieldBinding* b = any(bindings);
        if (QDockWidget* dock = manager->dockOf(b)) {
            dock->close();  // WA_DeleteOnClose: the binding goes with its dock
            return count("bind", "unbind");
        }
        return count("bind", "no-dock");
    }
    if (bindable_.empty()) return count("bind", "none");
    const Field& field = *any(bindable_);
    const QStringList types = manager->factory().typesFor(binding::describeField(field));
    binding::BindingSpec spec;
    spec.fieldPath = QString::fromStdString(field.path());
    spec.widgetType = types[pick(int(types.size()))];
    spec.force = chance(0.3);
    QString reason;
    if (manager->bind(spec, &reason)) {
        count("bind", "bind");
    } else {
        count("bind", "refused");
    }
}

// A bound widget changed by its user: the new value written and its change signal emitted, as a
// widget does for a user's change (widgets/steering_value.h), then editingFinished.
void Soak::nudgeWidget() {
    const auto& bindings = window_.bindings()->bindings();
    if (bindings.empty()) return bindWidget();
    QWidget* widget = any(bindings)->widget();
    if (!widget) return count("widget", "none");
    const QMetaObject* meta = widget->metaObject();
    const QMetaProperty property = meta->userProperty();
    if (!property.isValid() || !property.hasNotifySignal()) return count("widget", "no-property");
    QList<double> value = property.read(widget).value<QList<double>>();
    for (double& v : value) {
        const double scale = std::abs(v) > 1e-9 ? std::abs(v) : 1.0;
        v += std::normal_distribution<double>(0.0, 0.05)(rng_) * scale;
    }
    property.write(widget, QVariant::fromValue(value));
    const QList<double> shown = property.read(widget).value<QList<double>>();
    const QMetaMethod notify = property.notifySignal();
    if (notify.parameterCount() == 1) {
        notify.invoke(widget, Qt::DirectConnection, Q_ARG(QList<double>, shown));
    } else {
        notify.invoke(widget, Qt::DirectConnection);
    }
    const int finished = meta->indexOfSignal("editingFinished()");
    if (finished >= 0) meta->method(finished).invoke(widget, Qt::DirectConnection);
    count("widget", "changed");
}

// The model tree's "Plot" (into the current plot), View > New plot, a plot's Clear.
void Soak::plotField() {
    auto* plots = window_.feature<plots::PlotsFeature>();
    if (!plots || plottable_.empty()) return count("plot", "none");
    plots::PlotDocks* docks = plots->docks();
    if (int(docks->plots().size()) < kMaxPlots && chance(0.1)) {
        docks->newPlotAction()->trigger();
        return count("plot", "new");
    }
    plots::PlotPanel* current = docks->current();
    if (current && (current->seriesCount() > kMaxSeriesPerPlot || chance(0.1))) {
        current->clearSeries();
        return count("plot", "clear");
    }
    const Field& field = *any(plottable_);
    Q_EMIT window_.treePanel()->plotRequested(QString::fromStdString(field.path()));
    count("plot", "field");
}

// ------------------------------------------------------------------------- run, hold, pace

void Soak::runHold() {
    QAction* runHold = window_.runHoldAction();
    if (!runHold->isEnabled()) return count("run/hold", "disabled");
    const bool running = window_.worker()->state() == SimulatorState::Executing;
    if (!running && chance(0.3) && window_.stepAction()->isEnabled()) {
        window_.stepAction()->trigger();
        resumeAtMs_ = wall_.elapsed() + 2000;
        return count("run/hold", "step");
    }
    runHold->trigger();
    if (running)
        resumeAtMs_ = wall_.elapsed() + std::uniform_int_distribution<int>(1000, 5000)(rng_);
    count("run/hold", running ? "hold" : "run");
}

// The toolbar's pace: real time or accelerated (its factor spin box) for a few seconds.
void Soak::pace() {
    const bool realTime = chance(0.4);
    QAction* mode =
        actionByText(realTime ? QStringLiteral("Real time") : QStringLiteral("Accelerated"));
    if (!mode) return count("pace", "none");
    mode->trigger();
    if (!realTime) {
        for (QDoubleSpinBox* box : window_.findChildren<QDoubleSpinBox*>()) {
            if (box->toolTip().startsWith(QLatin1String("Acceleration factor"))) {
                box->setValue(std::exp(uniform(std::log(1.0), std::log(1000.0))));
                break;
            }
        }
    }
    paceChanged_ = true;
    resumeAtMs_ = wall_.elapsed() + std::uniform_int_distribution<int>(2000, 6000)(rng_);
    count("pace", realTime ? "realtime" : "accelerated");
}

}  // namespace leme::soak
