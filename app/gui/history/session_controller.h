#pragma once
// The workbench's side of a session (thesis 5.4.1, Figs 5.14, 5.15): records the live run into a
// session folder, opens a recorded session, plays a node's composed history back in the worker's
// simulator (which then only shows recorded values), and branches: reloads the scenario, brings
// it to the chosen time of the node exactly (prepareBranch), records a child node and goes live.
//
// The Session, its recorder and the playback are used on the simulation thread only (through
// the worker's tasks, or after the worker's thread has stopped); the GUI reads a copy of the
// node list, refreshed by each task.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "kernel/session.h"

namespace leme {
class Playback;
class SessionHistory;
class SessionRecorder;
}  // namespace leme

namespace leme::gui {

class SimulationWorker;

class SessionController : public QObject {
    Q_OBJECT
  public:
    enum class Mode { Closed, Live, Recording, Playback };
    using Opener = std::function<void(const QString& scenario)>;

    // `opener` opens a scenario in the window (so every panel is reset as for a user's open).
    SessionController(SimulationWorker& worker, Opener opener, QObject* parent = nullptr);
    ~SessionController() override;

    // Starts recording the open scenario into a new session folder, the root node at the current
    // simulation time.
    void record(const QString& directory, const QString& title);
    // Opens a session folder and loads its scenario; the outcome comes as opened().
    void open(const QString& directory);
    void close();

    // Plays back the composed history of `node` (stops a recording first).
    void select(const QString& node);
    void seek(Nanoseconds t);
    void setFactor(double factor);  // simulated seconds per wall second; negative plays back
    void setPlaying(bool playing);
    void stepFrame(int direction);  // +1 / -1: the next / previous recorded frame
    // A child of the played node at the playback time; the scenario reloads and runs live.
    void branchHere(const QString& title);

    void setTitle(const QString& node, const QString& title);
    void setNote(const QString& node, const QString& text);
    QString note(const QString& node) const;

    Mode mode() const { return mode_; }
    bool isOpen() const { return mode_ != Mode::Closed; }
    QString directory() const { return directory_; }
    const std::vector<SessionNode>& nodes() const { return nodes_; }
    QString currentNode() const { return current_; }
    Nanoseconds playbackTime() const { return playbackTime_; }
    Nanoseconds firstTime() const { return firstTime_; }
    Nanoseconds lastTime() const { return lastTime_; }
    bool isPlaying() const { return playing_; }
    double factor() const { return factor_; }

  Q_SIGNALS:
    // Before another session (or none) takes this one's place: last chance to save a note.
    void aboutToSwitch();
    void opened(bool ok, const QString& message);
    void changed();  // the nodes, the mode or the current node
    void playbackMoved(leme::Nanoseconds time);
    // Whether the frames the worker sends are recordings (playback) rather than the run; said
    // before the first played-back frame can arrive.
    void showingRecording(bool recording);
    void failed(const QString& message);
    // Work on the simulation thread the user waits for (opening a node), and its end.
    void working(const QString& what);
    void workDone();

  private:
    struct Shared;  // what the simulation thread owns
    void onLoaded(bool ok);
    void onWorkerClosing();
    void startBranch();
    void tick();
    void postSeek(Nanoseconds target, bool relative);
    void fail(const QString& message);
    void setMode(Mode mode);
    void showRecording(bool recording);
    void resetClosed();  // no session: mode, nodes, notes, current node, folder

    SimulationWorker& worker_;
    Opener opener_;
    std::shared_ptr<Shared> shared_;
    std::shared_ptr<Shared> pendingShared_;  // opened or branched, until the scenario loads
    Mode mode_ = Mode::Closed;
    QString directory_;
    QString scenario_;
    std::vector<SessionNode> nodes_;
    std::map<QString, QString> notes_;
    QString current_;
    Nanoseconds playbackTime_ = 0;
    Nanoseconds firstTime_ = 0;
    Nanoseconds lastTime_ = 0;
    double factor_ = 1.0;
    bool playing_ = false;
    bool seekInFlight_ = false;
    std::optional<Nanoseconds> queuedSeek_;  // the latest jump asked for while one was in flight
    QTimer playTimer_;
    QElapsedTimer wallClock_;

    enum class Pending { None, Open, Branch };
    Pending pending_ = Pending::None;
    QString branchParent_;
    Nanoseconds branchAt_ = 0;
    QString branchTitle_;
};

}  // namespace leme::gui
