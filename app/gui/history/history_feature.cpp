#include "app/gui/history/history_feature.h"

#include <QMainWindow>

#include "app/gui/delayed_progress.h"
#include "app/gui/history/history_panel.h"
#include "app/gui/history/session_controller.h"

namespace leme::gui {

HistoryFeature::HistoryFeature(const WorkbenchContext& context) : WorkbenchFeature(context) {
    sessions_ = new SessionController(*worker(), context.openScenario, this);
    panel_ = new HistoryPanel(*sessions_, window());
    dock_ = addDock(panel_, tr("History"), QStringLiteral("HistoryDock"), Qt::BottomDockWidgetArea,
                    QStringLiteral("PlotsDock"));
    // A recorded node on screen: the plots keep the live run, steering is refused.
    connect(sessions_, &SessionController::showingRecording, bus(), &WorkbenchBus::playbackChanged);
    // Progress for what takes over a second, as loading a scenario shows.
    auto* progress = new DelayedProgress(window());
    connect(sessions_, &SessionController::working, progress, &DelayedProgress::start);
    connect(sessions_, &SessionController::workDone, progress, &DelayedProgress::finish);
}

}  // namespace leme::gui
