#include "app/gui/views3d/views3d_feature.h"

#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QRegularExpression>
#include <array>

#include "app/gui/layout_store.h"
#include "app/gui/simulation_worker.h"
#include "app/gui/views3d/albedo_layer_source.h"
#include "app/gui/views3d/view_3d_holder.h"
#include "app/gui/views3d/view_inputs_panel.h"
#include "app/gui/views3d/views_3d_feeder.h"
#include "views/3d/attitude_view.h"
#include "views/3d/opengl_renderer.h"
#include "views/3d/orbit_view.h"
#include "views/model_tree_model.h"
#include "views/model_tree_panel.h"

namespace leme::gui::views3d {

Views3DFeature::Views3DFeature(const WorkbenchContext& context) : WorkbenchFeature(context) {
    // Qt 3D needs OpenGL (the offscreen platform has none): without it the docks say so.
    const bool hasGl = views::openGLIsAvailable();
    attitude_ = hasGl ? new views::AttitudeView(window()) : nullptr;
    orbit_ = hasGl ? new views::OrbitView(window()) : nullptr;
    feeder_ = new Views3DFeeder(attitude_, orbit_, this);
    albedoSource_ = new AlbedoLayerSource(worker(), orbit_, this);
    auto orNotice = [this](views::Scene3DWidget* view) -> QWidget* {
        if (view) return new View3DHolder(view, window());
        auto* notice = new QLabel(tr("No OpenGL: the 3D view is not available."), window());
        notice->setAlignment(Qt::AlignCenter);
        return notice;
    };
    QDockWidget* attitude = addDock(orNotice(attitude_), tr("Attitude"),
                                    QStringLiteral("AttitudeDock"), Qt::RightDockWidgetArea);
    QDockWidget* orbit = addDock(orNotice(orbit_), tr("Orbit"), QStringLiteral("OrbitDock"),
                                 Qt::RightDockWidgetArea);
    window()->splitDockWidget(attitude, orbit, Qt::Vertical);
    window()->resizeDocks({attitude}, {480}, Qt::Horizontal);
    if (attitude_) {
        connect(attitude_, &views::AttitudeView::panelEdited, this,
                [this](std::size_t panel, views::PanelEditor::Dimension dimension, double value) {
                    steerPanel(panel, static_cast<int>(dimension), value);
                });
        // A refused edit: the wing shows the model's geometry again.
        connect(context.tree->model(), &views::ModelTreeModel::steeringAnswered, this,
                [this](const SteeringCommand& command, bool ok, const QString&) {
                    const auto match = QRegularExpression(QStringLiteral("SAG(\\d)"))
                                           .match(QString::fromStdString(command.target));
                    if (ok || !match.hasMatch()) return;
                    const int panel = match.captured(1).toInt() - 1;
                    if (panel >= 0 && panel < 2)
                        attitude_->clearPanelPreview(static_cast<std::size_t>(panel));
                });
    }
    // Closed unless the scenario's layout opens them (its workbench.ini): without a GPU, Mesa
    // draws them in software on this machine's few cores, which an AFAP run needs.
    attitude->hide();
    orbit->hide();
    // A closed view is not fed (views_3d_feeder.cpp): opened again, it gets the newest frame.
    for (QDockWidget* dock : {attitude, orbit}) {
        connect(dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
            if (visible) feeder_->refresh();
        });
    }

    // Which fields feed the 3D views, and why one is not fed.
    viewInputs_ = new ViewInputsPanel(window());
    addDock(viewInputs_, tr("View inputs"), QStringLiteral("ViewInputsDock"),
            Qt::RightDockWidgetArea)
        ->hide();
}

void Views3DFeature::opened() {
    feeder_->setLayout(&worker()->layout(), worker()->epoch(), LayoutStore(worker()->scenario()));
    viewInputs_->show(feeder_->inputs());
    albedoSource_->refresh();
}

void Views3DFeature::closing() { feeder_->setLayout(nullptr, 0, LayoutStore()); }

void Views3DFeature::frame(const views::SimulationFrame& frame) { feeder_->showFrame(frame); }

void Views3DFeature::steerPanel(std::size_t panel, int dimension, double value) {
    static const std::array<const char*, 3> names{"Offset", "Width", "Height"};
    const QString name = QLatin1String(names[static_cast<std::size_t>(dimension)]);
    views::ModelTreeModel* model = context().tree->model();
    // The wing's parameter on its SAG; the CSS assembly takes it through the scenario's link
    // SAG_Y_* -> CSS_U_SAG*. A scenario with the CSS assembly but no SAG gets its input set.
    QString path = QStringLiteral("SAG%1.SAG_P_%2").arg(panel + 1).arg(name);
    if (!model->indexOfPath(path).isValid() && worker()->isReady()) {
        const std::string suffix = ".CSS_U_SAG" + std::to_string(panel + 1) + name.toStdString();
        const views::FrameLayout& layout = worker()->layout();
        for (std::size_t i = 0; i < layout.fieldCount(); ++i) {
            const std::string& field = layout.field(i).path();
            if (field.size() > suffix.size() && field.ends_with(suffix))
                path = QString::fromStdString(field);
        }
    }
    const QModelIndex index = model->indexOfPath(path);
    if (!index.isValid()) {
        attitude_->clearPanelPreview(panel);
        return;
    }
    model->steer(index, SteeringAction::Set, QString::number(value, 'g', 17));
}

}  // namespace leme::gui::views3d
