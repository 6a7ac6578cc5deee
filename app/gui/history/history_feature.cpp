#include "app/gui/history/history_feature.h"

#include <QMainWindow>
#include <QProgressDialog>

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
    connect(sessions_, &SessionController::working, this, [this](const QString& what) {
        delete progress_.data();
        progress_ = new QProgressDialog(what, QString(), 0, 0, window());
        progress_->setMinimumDuration(kProgressAfterMs);
        progress_->setWindowModality(Qt::WindowModal);
        progress_->setValue(0);
    });
    connect(sessions_, &SessionController::workDone, this, [this] { delete progress_.data(); });
}

}  // namespace leme::gui
