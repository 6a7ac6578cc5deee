#pragma once
// One feature of the workbench: plots, 3D views, bound widgets, history, breakpoints, the serial
// OBC, the scheduler, the thermal panel (each in its own folder and library under app/gui/).
// A feature makes its docks, actions and menus when it is created, from what the context gives;
// the main window then calls every feature, in the order they were made, at each point of a
// scenario's life, instead of hand-forwarding calls to named panels. Features do not know each
// other: what one asks of another (plot this field, playback started) goes through the
// WorkbenchBus's signals.

#include <QList>
#include <QObject>
#include <QString>
#include <functional>

#include "kernel/result.h"
#include "views/command_sender.h"
#include "views/simulation_frame.h"

class QAction;
class QDockWidget;
class QMainWindow;
class QUndoStack;

namespace leme {
class Simulator;
}
namespace leme::views {
class ModelTreePanel;
}

namespace leme::gui {

class LayoutStore;
class SimulationWorker;
class SteeringController;

// The requests features make of each other, and what the window tells all of them.
class WorkbenchBus : public QObject {
    Q_OBJECT
  public:
    using QObject::QObject;

  Q_SIGNALS:
    // Someone wants this field (or element, "Path[k]") plotted.
    void plotRequested(const QString& path);
    // A breakpoint on a field, with its value now as the suggestion.
    void breakpointRequested(const QString& path, const QString& value);
    // A widget bound to this field (empty: the linkage dialog chooses).
    void bindRequested(const QString& path);
    // The views show a recorded node (true) or the live run (false).
    void playbackChanged(bool playback);
    // Which file opened (scenario, or session), for the features that say where they are.
    void opened(const QString& path);
    // Part of the scenario's layout could not be restored (a bound widget, a plot); the window
    // reports it in the event log.
    void layoutProblem(const QString& message);
};

// What a feature may use; all of it outlives the features.
struct WorkbenchContext {
    QMainWindow* window = nullptr;
    SimulationWorker* worker = nullptr;
    // The one steering path (undo, playback refusal, answers reported in one place).
    SteeringController* steering = nullptr;
    views::CommandSender* sender = nullptr;  // the same controller, as the views take it
    views::ModelTreePanel* tree = nullptr;
    QUndoStack* undo = nullptr;
    WorkbenchBus* bus = nullptr;
    // Opens another scenario in the window (a session's node is a scenario).
    std::function<void(const QString&)> openScenario;
};

class WorkbenchFeature : public QObject {
    Q_OBJECT
  public:
    // Owned by the context's window.
    explicit WorkbenchFeature(const WorkbenchContext& context);

    // Entries for the menus; the window places them (View lists every dock by itself).
    virtual QList<QAction*> simulationActions() const { return {}; }
    virtual QList<QAction*> viewActions() const { return {}; }

    // A scenario (or a session's node) is open and its first frame is in worker()->frame().
    virtual void opened() {}
    // Before the scenario closes or another one opens: drop everything that points into it.
    virtual void closing() {}
    // Before the open scenario opens again (a branch; File > Open of the same one): drop what
    // points into the run, as closing() does; docks and widgets may stay, for reopened().
    virtual void reopening() { closing(); }
    // After opened(), when the scenario opened again has the rows it had (its models, fields
    // and entry points): show the new run in what was kept, in place of restoreLayout() and
    // layoutRestored(), so the window is not laid out and painted anew. False when that cannot
    // be (a kept binding no longer binds): the window then restores the whole layout, as for
    // another scenario. After reopening(), a load that fails calls closing().
    virtual bool reopened() { return true; }
    // A new frame on the GUI thread (about 10 a second while running).
    virtual void frame(const views::SimulationFrame& frame) { (void)frame; }
    // The simulation held on a breakpoint.
    virtual void breakpointHit(const QString& message) { (void)message; }
    // The scenario's layout: what the feature keeps beyond the docks' geometry (its plots' fields,
    // its bound widgets). restoreLayout runs before the window restores the dock state (so docks
    // made from it are placed), layoutRestored after (to open what the scenario needs).
    virtual void saveLayout(const LayoutStore& store) const { (void)store; }
    virtual void restoreLayout(const LayoutStore& store) { (void)store; }
    virtual void layoutRestored() {}
    // View > Reset layout: the user's layout is forgotten; what the feature keeps anyway.
    virtual void layoutReset() {}

  Q_SIGNALS:
    // A dock made after the window built its View menu (another plot), to be listed there.
    void dockAdded(QDockWidget* dock);

  protected:
    using Task = std::function<Result(Simulator&)>;
    using Answer = views::CommandSender::Answer;

    const WorkbenchContext& context() const { return context_; }
    QMainWindow* window() const { return context_.window; }
    SimulationWorker* worker() const { return context_.worker; }
    WorkbenchBus* bus() const { return context_.bus; }
    // Runs `task` on the simulation thread when a scenario is open (the answer on this thread).
    std::function<void(Task, Answer)> poster() const;
    // A dock of the window holding `panel`; with `besideObjectName`, tabbed with that dock.
    QDockWidget* addDock(QWidget* panel, const QString& title, const QString& objectName,
                         Qt::DockWidgetArea area, const QString& besideObjectName = QString());

  private:
    WorkbenchContext context_;
};

}  // namespace leme::gui
