#include "app/gui/scripts/scripts_feature.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QPointer>
#include <cstring>
#include <memory>

#include "app/gui/scripts/scripts_panel.h"
#include "kernel/field_string.h"
#include "kernel/simulator.h"

namespace leme::gui::scripts {

ScriptsFeature::ScriptsFeature(const WorkbenchContext& context) : WorkbenchFeature(context) {
    panel_ = new ScriptsPanel(window());
    dock_ = addDock(panel_, tr("Scripts"), QStringLiteral("ScriptsDock"), Qt::RightDockWidgetArea);
    dock_->hide();
    connect(panel_, &ScriptsPanel::reloadRequested, this, &ScriptsFeature::reload);
}

void ScriptsFeature::opened() {
    // The models with code to reload, and their files, read on the simulation thread.
    struct Found {
        QStringList instances;
        QStringList files;
    };
    auto found = std::make_shared<Found>();
    QPointer<ScriptsPanel> panel = panel_;
    QPointer<QDockWidget> dock = dock_;
    poster()(
        [found](Simulator& sim) {
            for (const auto& model : sim.models()) {
                if (!model->canReloadCode()) continue;
                const Field* file = sim.findField(model->path() + ".Python_Y_ScriptPath");
                if (!file) continue;
                FieldString text;
                std::memcpy(static_cast<void*>(&text), file->data(), sizeof(text));
                found->instances << QString::fromStdString(model->path());
                found->files << QString::fromStdString(text.str());
            }
            return Result::success();
        },
        [found, panel, dock](const Result&) {
            if (panel) panel->setScripts(found->instances, found->files);
            // A scenario with scripts opens on them, as it opened to be edited.
            if (dock && !found->instances.isEmpty()) dock->show();
        });
}

void ScriptsFeature::closing() { panel_->setScripts({}, {}); }

void ScriptsFeature::reload(const QString& instance) {
    QPointer<ScriptsPanel> panel = panel_;
    context().sender->send({SteeringAction::Reload, instance.toStdString(), {}},
                           [panel](const Result& r) {
                               if (panel)
                                   panel->showAnswer(r.ok, QString::fromStdString(r.message));
                           });
}

}  // namespace leme::gui::scripts
