#include "app/gui/plots/plots_feature.h"

#include <QDockWidget>
#include <QMainWindow>
#include <utility>

#include "app/gui/layout_store.h"
#include "app/gui/plots/plot_docks.h"
#include "app/gui/simulation_worker.h"

namespace leme::gui::plots {

namespace {
// One record per plot, its fields as text: plots/list/1/fields=A.X, B.Y[2]
const QString kPlotsKey = QStringLiteral("plots/list");
const QString kFieldsKey = QStringLiteral("fields");
const QString kOlderKey = QStringLiteral("plots/fields");  // a list of lists, before records
}  // namespace

PlotsFeature::PlotsFeature(const WorkbenchContext& context) : WorkbenchFeature(context) {
    docks_ = new PlotDocks(window(), &worker()->history());
    // A tab beside the event log, so the default layout keeps its shape.
    if (auto* log = window()->findChild<QDockWidget*>(QStringLiteral("EventLogDock"))) {
        window()->tabifyDockWidget(log, docks_->firstDock());
    }
    connect(docks_, &PlotDocks::dockAdded, this, &WorkbenchFeature::dockAdded);
    connect(bus(), &WorkbenchBus::plotRequested, docks_,
            [this](const QString& path) { docks_->plotField(path); });
    // While a session plays back, the plots keep the live run.
    connect(bus(), &WorkbenchBus::playbackChanged, docks_, &PlotDocks::setFrozen);
}

PlotPanel* PlotsFeature::first() const { return docks_->first(); }

QList<QAction*> PlotsFeature::viewActions() const { return {docks_->newPlotAction()}; }

void PlotsFeature::opened() {
    // A reopen keeps the plots detached: reopened() or restoreLayout() gives them the new layout.
    if (reopenFields_.isEmpty()) docks_->setFrameLayout(&worker()->layout());
}

void PlotsFeature::closing() {
    reopenFields_.clear();
    docks_->setFrameLayout(nullptr);
}

void PlotsFeature::reopening() {
    // A reopen begun before the last one's reopened(): its plots are empty, the fields kept.
    if (reopenFields_.isEmpty()) reopenFields_ = docks_->fieldLists();
    docks_->detachForReopen();
}

bool PlotsFeature::reopened() {
    // The same docks, the same fields, the new run's values (from its time on).
    const QVariantList fields = std::exchange(reopenFields_, {});
    if (docks_->reattach(&worker()->layout())) return true;
    docks_->setFrameLayout(&worker()->layout());
    return docks_->restoreFieldLists(fields).isEmpty();
}

void PlotsFeature::frame(const views::SimulationFrame& frame) { docks_->showFrame(frame); }

void PlotsFeature::saveLayout(const LayoutStore& store) const {
    QList<QVariantMap> records;
    for (const QVariant& fields : docks_->fieldLists()) {
        records << QVariantMap{{kFieldsKey, fields.toStringList()}};
    }
    store.setRecords(kPlotsKey, records);
}

void PlotsFeature::restoreLayout(const LayoutStore& store) {
    // Not reopened in place: the layout says which fields.
    if (!reopenFields_.isEmpty()) docks_->setFrameLayout(&worker()->layout());
    reopenFields_.clear();
    const QList<QVariantMap> records = store.records(kPlotsKey);
    QVariantList lists;
    for (const QVariantMap& record : records) {
        lists << LayoutStore::textList(record.value(kFieldsKey));
    }
    const QStringList unknown =
        docks_->restoreFieldLists(records.isEmpty() ? store.value(kOlderKey).toList() : lists);
    for (const QString& path : unknown) {
        Q_EMIT bus()->layoutProblem(
            tr("[plots]: %1 is not a field this scenario can plot").arg(path));
    }
}

}  // namespace leme::gui::plots
