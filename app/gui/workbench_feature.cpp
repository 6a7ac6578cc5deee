#include "app/gui/workbench_feature.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>

#include "app/gui/scrolling_dock_content.h"
#include "app/gui/simulation_worker.h"

namespace leme::gui {

WorkbenchFeature::WorkbenchFeature(const WorkbenchContext& context)
    : QObject(context.window), context_(context) {}

std::function<void(WorkbenchFeature::Task, WorkbenchFeature::Answer)> WorkbenchFeature::poster()
    const {
    SimulationWorker* worker = context_.worker;
    return [worker](Task task, Answer answer) {
        if (worker->isReady()) worker->runTask(std::move(task), std::move(answer));
    };
}

QDockWidget* WorkbenchFeature::addDock(QWidget* panel, const QString& title,
                                       const QString& objectName, Qt::DockWidgetArea area,
                                       const QString& besideObjectName) {
    auto* dock = new QDockWidget(title, context_.window);
    dock->setObjectName(objectName);
    dock->setWidget(scrollingDockContent(panel));
    context_.window->addDockWidget(area, dock);
    if (!besideObjectName.isEmpty()) {
        if (auto* beside = context_.window->findChild<QDockWidget*>(besideObjectName)) {
            context_.window->tabifyDockWidget(beside, dock);
        }
    }
    return dock;
}

}  // namespace leme::gui
