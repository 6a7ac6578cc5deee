#pragma once
// The workbench's extra docks and dialogs, kept out of main_window.cpp: the Qt 3D attitude and
// orbit views fed from the frames (issue 8), the breakpoints dialog, the plots, the scheduler and
// the serial OBC panel (issue 9).
// The main window creates it with its docks and forwards the scenario's lifecycle and the frames.

#include <QObject>

#include "views/command_sender.h"
#include "views/simulation_frame.h"

class QAction;
class QDockWidget;
class QMainWindow;

namespace leme::views {
class AttitudeView;
class ModelTreePanel;
class OrbitView;
}  // namespace leme::views

namespace leme::gui {
class SimulationWorker;
}

namespace leme::gui::panels {

class AlbedoLayerSource;
class BreakpointsDialog;
class PlotDocks;
class PlotPanel;
class SchedulerPanel;
class SerialObcPanel;
class Views3DFeeder;
class ViewInputsPanel;
}  // namespace leme::gui::panels
namespace leme::gui::thermal {
class ThermalPanel;
}
namespace leme::gui::panels {

class WorkbenchPanels : public QObject {
    Q_OBJECT
  public:
    // Steering commands go through `steering`, the workbench's one path.
    WorkbenchPanels(QMainWindow* window, SimulationWorker* worker, views::CommandSender* steering,
                    views::ModelTreePanel* tree);

    void scenarioClosed();  // before another one opens
    void scenarioLoaded();
    void layoutRestored();  // after the main window restored the dock layout
    void showFrame(const views::SimulationFrame& frame);
    void breakpointHit(const QString& message);

    QAction* breakpointsAction() const { return breakpointsAction_; }
    views::AttitudeView* attitudeView() const { return attitude_; }
    views::OrbitView* orbitView() const { return orbit_; }
    Views3DFeeder* feeder() const { return feeder_; }
    AlbedoLayerSource* albedoSource() const { return albedoSource_; }
    BreakpointsDialog* breakpoints() const { return breakpoints_; }
    PlotPanel* plots() const;  // the first plot
    PlotDocks* plotDocks() const { return plotDocks_; }
    SchedulerPanel* scheduler() const { return scheduler_; }
    SerialObcPanel* serialObc() const { return serialObc_; }
    thermal::ThermalPanel* thermal() const { return thermal_; }
    ViewInputsPanel* viewInputs() const { return viewInputs_; }
    QDockWidget* thermalDock() const { return thermalDock_; }
    QDockWidget* plotsDock() const;

  private:
    void askBreakpoint(const QString& path, const QString& value);
    // A wing dimension dragged in the attitude view, sent as the model tree sends a set (so it
    // is journaled and undoable).
    void steerPanel(std::size_t panel, int dimension, double value);
    QDockWidget* addDock(QWidget* panel, const QString& title, const QString& objectName,
                         Qt::DockWidgetArea area);

    QMainWindow* window_;
    SimulationWorker* worker_;
    views::ModelTreePanel* tree_;
    views::AttitudeView* attitude_;
    views::OrbitView* orbit_;
    Views3DFeeder* feeder_;
    AlbedoLayerSource* albedoSource_;
    BreakpointsDialog* breakpoints_;
    PlotDocks* plotDocks_;
    SchedulerPanel* scheduler_;
    SerialObcPanel* serialObc_;
    thermal::ThermalPanel* thermal_ = nullptr;
    ViewInputsPanel* viewInputs_ = nullptr;
    QDockWidget* viewInputsDock_ = nullptr;
    QDockWidget* thermalDock_ = nullptr;
    QDockWidget* serialObcDock_;
    QAction* breakpointsAction_;
};

}  // namespace leme::gui::panels
