#include "app/gui/thermal/thermal_feature.h"

#include <QDockWidget>
#include <QMainWindow>

#include "app/gui/simulation_worker.h"
#include "app/gui/thermal/thermal_panel.h"

namespace leme::gui::thermal {

ThermalFeature::ThermalFeature(const WorkbenchContext& context) : WorkbenchFeature(context) {
    panel_ = new ThermalPanel(window());
    // A tab beside the plots: a strip of hundreds of nodes wants the width.
    dock_ = addDock(panel_, tr("Thermal"), QStringLiteral("ThermalDock"), Qt::BottomDockWidgetArea,
                    QStringLiteral("PlotsDock"));
    dock_->hide();
    connect(panel_, &ThermalPanel::plotRequested, bus(), &WorkbenchBus::plotRequested);
}

void ThermalFeature::opened() { panel_->setFrameLayout(&worker()->layout()); }

void ThermalFeature::closing() { panel_->setFrameLayout(nullptr); }

void ThermalFeature::frame(const views::SimulationFrame& frame) { panel_->showFrame(frame); }

void ThermalFeature::layoutRestored() {
    if (!panel_->hasNetworks()) return;
    dock_->show();
    dock_->raise();
}

}  // namespace leme::gui::thermal
