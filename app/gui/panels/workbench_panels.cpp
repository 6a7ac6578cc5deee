#include "app/gui/panels/workbench_panels.h"

#include <QAction>
#include <QDockWidget>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QOpenGLContext>
#include <QRegularExpression>
#include <array>

#include "app/gui/layout_store.h"
#include "app/gui/panels/albedo_layer_source.h"
#include "app/gui/panels/breakpoints_dialog.h"
#include "app/gui/panels/plot_docks.h"
#include "app/gui/panels/plot_panel.h"
#include "app/gui/panels/scheduler_panel.h"
#include "app/gui/panels/serial_obc_panel.h"
#include "app/gui/panels/view_3d_holder.h"
#include "app/gui/panels/view_inputs_panel.h"
#include "app/gui/panels/views_3d_feeder.h"
#include "app/gui/simulation_worker.h"
#include "app/gui/thermal/thermal_panel.h"
#include "views/3d/attitude_view.h"
#include "views/3d/orbit_view.h"
#include "views/model_tree_model.h"
#include "views/model_tree_panel.h"

namespace leme::gui::panels {

WorkbenchPanels::WorkbenchPanels(QMainWindow* window, SimulationWorker* worker,
                                 views::CommandSender* steering, views::ModelTreePanel* tree)
    : QObject(window), window_(window), worker_(worker), tree_(tree) {
    auto poster = [worker](SimulationWorker::Task task, views::CommandSender::Answer answer) {
        if (worker->isReady()) worker->runTask(std::move(task), std::move(answer));
    };

    // Qt 3D needs OpenGL (the offscreen platform has none): without it the docks say so.
    QOpenGLContext probe;
    const bool hasGl = probe.create();
    attitude_ = hasGl ? new views::AttitudeView(window) : nullptr;
    orbit_ = hasGl ? new views::OrbitView(window) : nullptr;
    feeder_ = new Views3DFeeder(attitude_, orbit_, this);
    albedoSource_ = new AlbedoLayerSource(worker_, orbit_, this);
    auto orNotice = [this](views::Scene3DWidget* view) -> QWidget* {
        if (view) return new View3DHolder(view, window_);
        auto* notice = new QLabel(tr("No OpenGL: the 3D view is not available."), window_);
        notice->setAlignment(Qt::AlignCenter);
        return notice;
    };
    QDockWidget* attitude = addDock(orNotice(attitude_), tr("Attitude"),
                                    QStringLiteral("AttitudeDock"), Qt::RightDockWidgetArea);
    QDockWidget* orbit = addDock(orNotice(orbit_), tr("Orbit"), QStringLiteral("OrbitDock"),
                                 Qt::RightDockWidgetArea);
    window->splitDockWidget(attitude, orbit, Qt::Vertical);
    window->resizeDocks({attitude}, {480}, Qt::Horizontal);
    if (attitude_) {
        connect(attitude_, &views::AttitudeView::panelEdited, this,
                [this](std::size_t panel, views::PanelEditor::Dimension dimension, double value) {
                    steerPanel(panel, static_cast<int>(dimension), value);
                });
        // A refused edit: the wing shows the model's geometry again.
        connect(tree_->model(), &views::ModelTreeModel::steeringAnswered, this,
                [this](const SteeringCommand& command, bool ok, const QString&) {
                    const auto match = QRegularExpression(QStringLiteral("SAG(\\d)"))
                                           .match(QString::fromStdString(command.target));
                    if (ok || !match.hasMatch()) return;
                    const int panel = match.captured(1).toInt() - 1;
                    if (panel >= 0 && panel < 2)
                        attitude_->clearPanelPreview(static_cast<std::size_t>(panel));
                });
    }
    // Closed by default: without a GPU, Mesa renders them in software on this machine's few
    // cores, which an AFAP run needs; View > Attitude / Orbit opens them.
    attitude->hide();
    orbit->hide();

    plotDocks_ = new PlotDocks(window, &worker->history());
    QDockWidget* plotsDock = plotDocks_->firstDock();
    scheduler_ = new SchedulerPanel(poster, steering, window);
    QDockWidget* schedulerDock = addDock(scheduler_, tr("Scheduler"),
                                         QStringLiteral("SchedulerDock"), Qt::BottomDockWidgetArea);
    // Tabbed with the first bottom dock (the event log), so the default layout keeps its shape.
    for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
        if (dock != plotsDock && dock != schedulerDock &&
            window->dockWidgetArea(dock) == Qt::BottomDockWidgetArea) {
            window->tabifyDockWidget(dock, plotsDock);
            window->tabifyDockWidget(plotsDock, schedulerDock);
            dock->raise();
            break;
        }
    }

    // The serial OBC panel (issue 9) docks on the right, closed until a scenario has an ObcIF.
    serialObc_ = new SerialObcPanel(steering, window);
    serialObcDock_ = addDock(serialObc_, tr("Serial OBC"), QStringLiteral("SerialObcDock"),
                             Qt::RightDockWidgetArea);
    serialObcDock_->hide();

    // Which fields feed the 3D views, and why one is not fed (with the scenario's other docks).
    viewInputs_ = new ViewInputsPanel(window);
    viewInputsDock_ = addDock(viewInputs_, tr("View inputs"), QStringLiteral("ViewInputsDock"),
                              Qt::RightDockWidgetArea);
    viewInputsDock_->hide();

    // The thermal panel (issue 15) docks at the bottom, opened for scenarios with a network.
    thermal_ = new thermal::ThermalPanel(window);
    thermalDock_ =
        addDock(thermal_, tr("Thermal"), QStringLiteral("ThermalDock"), Qt::BottomDockWidgetArea);
    // A tab beside the plots: a strip of hundreds of nodes wants the width.
    window->tabifyDockWidget(plotsDock, thermalDock_);
    thermalDock_->hide();
    connect(thermal_, &thermal::ThermalPanel::plotRequested, this,
            [this](const QString& path) { plotDocks_->plotField(path); });

    breakpoints_ = new BreakpointsDialog(poster, window);
    breakpointsAction_ = new QAction(tr("&Breakpoints…"), this);
    breakpointsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_B));
    connect(breakpointsAction_, &QAction::triggered, this, [this] {
        breakpoints_->refresh();
        breakpoints_->show();
        breakpoints_->raise();
    });

    connect(tree, &views::ModelTreePanel::plotRequested, this,
            [this](const QString& path) { plotDocks_->plotField(path); });
    connect(tree, &views::ModelTreePanel::breakpointRequested, this,
            [this](const QString& path, const QString& value) { askBreakpoint(path, value); });
}

PlotPanel* WorkbenchPanels::plots() const { return plotDocks_->first(); }

QDockWidget* WorkbenchPanels::plotsDock() const { return plotDocks_->firstDock(); }

void WorkbenchPanels::steerPanel(std::size_t panel, int dimension, double value) {
    static const std::array<const char*, 3> names{"Offset", "Width", "Height"};
    const QString name = QLatin1String(names[static_cast<std::size_t>(dimension)]);
    views::ModelTreeModel* model = tree_->model();
    // The wing's parameter on its SAG; the CSS assembly takes it through the scenario's link
    // SAG_Y_* -> CSS_U_SAG*. A scenario with the CSS assembly but no SAG gets its input set.
    QString path = QStringLiteral("SAG%1.SAG_P_%2").arg(panel + 1).arg(name);
    if (!model->indexOfPath(path).isValid() && worker_->isReady()) {
        const std::string suffix = ".CSS_U_SAG" + std::to_string(panel + 1) + name.toStdString();
        const views::FrameLayout& layout = worker_->layout();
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

QDockWidget* WorkbenchPanels::addDock(QWidget* panel, const QString& title,
                                      const QString& objectName, Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, window_);
    dock->setObjectName(objectName);
    dock->setWidget(panel);
    window_->addDockWidget(area, dock);
    return dock;
}

void WorkbenchPanels::scenarioClosed() {
    feeder_->setLayout(nullptr, 0, LayoutStore());
    plotDocks_->setFrameLayout(nullptr);
    serialObc_->setFrameLayout(nullptr);
    thermal_->setFrameLayout(nullptr);
    scheduler_->setActive(false);
    breakpoints_->clear();
}

void WorkbenchPanels::scenarioLoaded() {
    feeder_->setLayout(&worker_->layout(), worker_->epoch(), LayoutStore(worker_->scenario()));
    viewInputs_->show(feeder_->inputs());
    plotDocks_->setFrameLayout(&worker_->layout());
    serialObc_->setFrameLayout(&worker_->layout());
    thermal_->setFrameLayout(&worker_->layout());
    scheduler_->setActive(true);
    breakpoints_->refresh();
    albedoSource_->refresh();
    showFrame(worker_->frame());
}

void WorkbenchPanels::layoutRestored() {
    // A scenario with an OBC link opens its panel, whatever the saved layout says.
    if (serialObc_->hasLink()) {
        serialObcDock_->show();
        serialObcDock_->raise();
    }
    if (thermal_->hasNetworks()) {
        thermalDock_->show();
        thermalDock_->raise();
    }
}

void WorkbenchPanels::showFrame(const views::SimulationFrame& frame) {
    feeder_->showFrame(frame);
    plotDocks_->showFrame(frame);
    serialObc_->showFrame(frame);
    thermal_->showFrame(frame);
}

void WorkbenchPanels::breakpointHit(const QString& message) {
    breakpoints_->showHit(message);
    breakpoints_->refresh();
}

void WorkbenchPanels::askBreakpoint(const QString& path, const QString& value) {
    bool ok = false;
    const bool numeric = !value.isEmpty() && !value.startsWith(QLatin1Char('[')) &&
                         !value.startsWith(QLatin1Char('"'));
    const QString suggestion = numeric ? QStringLiteral("%1 > %2").arg(path, value)
                                       : QStringLiteral("%1 changes").arg(path);
    const QString rule = QInputDialog::getText(
        window_, tr("Breakpoint on %1").arg(path),
        tr("Rule (PATH OP VALUE with OP one of < <= > >= == != crosses, or PATH changes; "
           "';' between rules):"),
        QLineEdit::Normal, suggestion, &ok);
    if (!ok || rule.trimmed().isEmpty()) return;
    QString name = path.section(QLatin1Char('.'), -1);
    for (int n = 2; breakpoints_->rowOf(name) >= 0; ++n) {
        name = path.section(QLatin1Char('.'), -1) + QString::number(n);
    }
    breakpoints_->addBreakpoint(name, rule.trimmed(), true);
    breakpoints_->show();
    breakpoints_->raise();
}

}  // namespace leme::gui::panels
