#include "app/gui/serial_obc/serial_obc_feature.h"

#include <QDockWidget>
#include <QMainWindow>

#include "app/gui/serial_obc/serial_obc_panel.h"
#include "app/gui/simulation_worker.h"

namespace leme::gui::serial_obc {

SerialObcFeature::SerialObcFeature(const WorkbenchContext& context) : WorkbenchFeature(context) {
    panel_ = new SerialObcPanel(context.sender, window());
    dock_ =
        addDock(panel_, tr("Serial OBC"), QStringLiteral("SerialObcDock"), Qt::RightDockWidgetArea);
    dock_->hide();
}

void SerialObcFeature::opened() { panel_->setFrameLayout(&worker()->layout()); }

void SerialObcFeature::closing() { panel_->setFrameLayout(nullptr); }

void SerialObcFeature::frame(const views::SimulationFrame& frame) { panel_->showFrame(frame); }

void SerialObcFeature::layoutRestored() {
    if (!panel_->hasLink()) return;
    dock_->show();
    dock_->raise();
}

}  // namespace leme::gui::serial_obc
