#include "app/gui/scheduler/scheduler_feature.h"

#include <QMainWindow>

#include "app/gui/scheduler/scheduler_panel.h"

namespace leme::gui::scheduler {

SchedulerFeature::SchedulerFeature(const WorkbenchContext& context) : WorkbenchFeature(context) {
    panel_ = new SchedulerPanel(poster(), context.steering, window());
    addDock(panel_, tr("Scheduler"), QStringLiteral("SchedulerDock"), Qt::BottomDockWidgetArea,
            QStringLiteral("PlotsDock"));
}

void SchedulerFeature::opened() { panel_->setActive(true); }

void SchedulerFeature::closing() { panel_->setActive(false); }

void SchedulerFeature::reopening() { panel_->pause(); }

}  // namespace leme::gui::scheduler
