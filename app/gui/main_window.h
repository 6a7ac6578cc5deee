#pragma once
// The workbench window (thesis 5.4.1): the model tree, the event log and the console as dockable
// panels around the simulation worker, a toolbar and menus to open a scenario, run, hold, step,
// choose the pace and store or restore snapshots, record, open and play back sessions with their
// history tree, and a status bar with the run's vital signs. The layout of the panels is kept per
// scenario (layout_store.h).

#include <QMainWindow>
#include <QMessageBox>
#include <QPointer>
#include <QStringList>
#include <deque>
#include <functional>
#include <vector>

#include "app/gui/delayed_progress.h"
#include "app/gui/file_chooser.h"
#include "app/gui/workbench_feature.h"
#include "kernel/result.h"
#include "kernel/steering_command.h"
#include "kernel/time_keeper.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QDoubleSpinBox;
class QMenu;
class QUndoStack;

namespace leme {
class Simulator;
}

namespace leme::views {
class ConsolePanel;
class EventLogPanel;
class ModelTreeModel;
class ModelTreePanel;
struct SimulationFrame;
}  // namespace leme::views

namespace leme::gui {

class HistoryFeature;
class HistoryPanel;
class SessionController;
class SimulationStatus;
class SimulationWorker;
class SteeringController;
class WorkbenchBus;
class WorkbenchFeature;
namespace binding {
class BindingManager;
}

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a scenario folder or .leme file; the outcome arrives as scenarioLoaded. A path that
    // does not parse as a scenario is refused before the open one closes, which stays open.
    void openScenario(const QString& path);
    // A session folder (it holds session.txt) opens as a session, anything else as a scenario.
    void openPath(const QString& path);
    static bool isSessionFolder(const QString& path);
    // Checks a journal file whole against the open scenario and schedules it (File > Replay
    // journal, `leme --journal`); every error of the file is shown and nothing of it is applied.
    void replayJournal(const QString& path);
    // Restores a snapshot file (File > Restore snapshot); a file that is not one is refused with
    // the reason and changes nothing.
    void restoreSnapshot(const QString& file);
    // Load errors go to stderr instead of a message box (the --screenshot mode).
    void setReportErrorsToStderr(bool toStderr) { errorsToStderr_ = toStderr; }

    SimulationWorker* worker() const { return worker_; }
    // The workbench's features (workbench_feature.h), in the order they were made.
    const std::vector<WorkbenchFeature*>& features() const { return features_; }
    template <class Feature>
    Feature* feature() const {
        for (WorkbenchFeature* f : features_) {
            if (auto* wanted = qobject_cast<Feature*>(f)) return wanted;
        }
        return nullptr;
    }
    binding::BindingManager* bindings() const;
    views::ModelTreeModel* treeModel() const { return treeModel_; }
    views::ModelTreePanel* treePanel() const { return treePanel_; }
    views::EventLogPanel* logPanel() const { return logPanel_; }
    views::ConsolePanel* console() const { return console_; }
    SimulationStatus* status() const { return status_; }
    QUndoStack* undoStack() const { return undo_; }
    SteeringController* steering() const { return steering_; }
    QAction* runHoldAction() const { return runHold_; }
    QAction* stepAction() const { return step_; }
    QString lastBreakpoint() const { return lastBreakpoint_; }
    SessionController* sessions() const;
    HistoryPanel* historyPanel() const;
    WorkbenchBus* bus() const { return bus_; }
    // Writes the current layout as the scenario's default (workbench.ini beside it).
    bool saveLayoutAsScenarioDefault(QString* error);

  Q_SIGNALS:
    // A load's end, once its layout is restored; false if it failed, or if the window closed
    // before the load finished.
    void scenarioLoaded(bool ok);

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void createActions();
    void createMenus();
    void createToolBar();
    void createDocks();
    // Every feature, each in its folder under app/gui/ (plots first: others tab beside them).
    void createFeatures();
    QDockWidget* addPanel(QWidget* panel, const QString& title, const QString& objectName,
                          Qt::DockWidgetArea area);

    void chooseScenario();
    void chooseSession();
    void recordSession();
    void connectSessions();
    void onLoaded(bool ok, const QStringList& errors);
    // Runs the load's steps one a turn of the event loop, after the timers due by then; the
    // rest not at all if another load began meanwhile.
    void runLoadSteps(std::deque<std::function<void()>> steps);
    // Holds the window's painting while a load lays it out, or lets it paint again.
    void holdPainting(bool hold);
    // Whether `path` is a scenario that parses (a folder holding scenario.leme, or a .leme file).
    static bool readsAsScenario(const QString& path, QStringList& errors);
    // Closes what is open and loads `path` (openScenario without the check).
    void load(const QString& path);
    void showLoadErrors(const QString& path, const QStringList& errors);
    void onFrame(const views::SimulationFrame& frame);
    void onBreakpoint(const QString& message);
    void refreshState();
    void toggleRun();
    void applySpeed();
    void storeSnapshot();
    void chooseSnapshot();
    void chooseJournal();
    void runWithProgress(const QString& label, std::function<Result(Simulator&)> task,
                         const QString& doneMessage);
    // Every steering answer, from every entry point: the status bar, and the event log for a
    // refusal (an applied command is in the log already, as the kernel journals it).
    void showSteeringAnswer(const SteeringCommand& command, bool ok, const QString& message);
    // A command refused during playback: say why and offer "Branch here".
    void offerBranchHere(const QString& reason);
    // A warning in the event log, at the newest frame's time.
    void logWarning(const char* source, const QString& message);

    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void saveLayout();
    void restoreLayout();
    // The layout's restore in steps: each feature's, then the window's dock state.
    std::deque<std::function<void()>> layoutSteps();
    void chooseLanguage(const QString& language);

    SimulationWorker* worker_;
    views::ModelTreeModel* treeModel_;
    views::ModelTreePanel* treePanel_ = nullptr;
    views::EventLogPanel* logPanel_ = nullptr;
    views::ConsolePanel* console_ = nullptr;
    SimulationStatus* status_ = nullptr;
    WorkbenchBus* bus_;
    std::vector<WorkbenchFeature*> features_;
    HistoryFeature* history_ = nullptr;  // File > Open session, Record session, the quit prompt
    QUndoStack* undo_;
    SteeringController* steering_ = nullptr;
    QPointer<QMessageBox> branchOffer_;  // one at a time: a drag in playback is many refusals
    FileChooser files_{this};            // the File menu's choices, each with its kept dialog
    QMenu* viewMenu_ = nullptr;
    QAction* lastDockAction_ = nullptr;  // where View lists the next dock made later
    QMenu* recentMenu_ = nullptr;
    DelayedProgress* loadProgress_ = new DelayedProgress(this);  // a load over a second
    int loadGeneration_ = 0;      // load() counts; a step of an older load is dropped
    bool layoutPending_ = false;  // loaded, its layout not yet restored: nothing to save
    bool reopening_ = false;      // the load in progress opens the open scenario again
    QByteArray defaultLayout_;

    QAction* open_ = nullptr;
    QAction* openSession_ = nullptr;
    QAction* recordSession_ = nullptr;
    QAction* storeSnapshot_ = nullptr;
    QAction* restoreSnapshot_ = nullptr;
    QAction* replayJournal_ = nullptr;
    QAction* runHold_ = nullptr;
    QAction* step_ = nullptr;
    QActionGroup* modes_ = nullptr;
    QAction* afap_ = nullptr;
    QAction* realTime_ = nullptr;
    QAction* accelerated_ = nullptr;
    QDoubleSpinBox* factor_ = nullptr;
    QList<QAction*> needsScenario_;

    bool errorsToStderr_ = false;
    QString lastBreakpoint_;
};

}  // namespace leme::gui
