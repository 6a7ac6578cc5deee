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
    scriptsFound_ = false;
    layoutRestored_ = false;
    QPointer<ScriptsFeature> self = this;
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
        [found, self](const Result&) {
            if (!self) return;
            self->panel_->setScripts(found->instances, found->files);
            self->scriptsFound_ = !found->instances.isEmpty();
            self->showIfBoth();
        });
}

void ScriptsFeature::layoutRestored() {
    layoutRestored_ = true;
    showIfBoth();
}

void ScriptsFeature::showIfBoth() {
    // A scenario with scripts opens on them, as it opened to be edited. The answer from the
    // simulation thread and the window's layout (whose restoreState hides the docks its state
    // had hidden) come in either order: the dock is shown after both. The same scenario opened
    // again in place (a branch) restores no layout: the dock stays as the user left it.
    if (scriptsFound_ && layoutRestored_) dock_->show();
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
