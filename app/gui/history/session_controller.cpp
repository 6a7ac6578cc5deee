#include "app/gui/history/session_controller.h"

#include <QDir>
#include <QFileInfo>
#include <QPointer>
#include <algorithm>

#include "app/gui/simulation_worker.h"
#include "kernel/scenario_loader.h"
#include "kernel/session_branch.h"
#include "kernel/session_history.h"
#include "kernel/session_recorder.h"
#include "kernel/simulator.h"

namespace leme::gui {

namespace {
constexpr int kPlaybackTickMs = 33;  // ~30 seeks a second; frames reach the GUI at up to 60 Hz

// A node's title is one line of the session's tree.txt: no line break or other control character.
bool isOneLine(const QString& title) {
    return std::none_of(title.begin(), title.end(),
                        [](QChar c) { return c.category() == QChar::Other_Control; });
}
}  // namespace

struct SessionController::Shared {
    Session session;
    std::unique_ptr<SessionRecorder> recorder;
    std::unique_ptr<SessionHistory> history;
    std::unique_ptr<Playback> playback;

    // On the simulation thread: records `node` from now on.
    Result startRecording(Simulator& sim, const SessionNode& node) {
        recorder = std::make_unique<SessionRecorder>(sim, session, node);
        Result r = recorder->start();
        if (!r) recorder.reset();
        return r;
    }

    // On the simulation thread (or with it stopped).
    Result stopRecording() {
        if (!recorder) return Result::success();
        Result r = recorder->finish();
        recorder.reset();
        return r;
    }
};

// What a task hands back to the GUI thread.
struct SessionSnapshot {
    std::vector<SessionNode> nodes;
    Nanoseconds time = 0;
    Nanoseconds first = 0;
    Nanoseconds last = 0;
};

SessionController::SessionController(SimulationWorker& worker, Opener opener, QObject* parent)
    : QObject(parent), worker_(worker), opener_(std::move(opener)) {
    connect(&worker_, &SimulationWorker::loaded, this, [this](bool ok) { onLoaded(ok); });
    connect(&worker_, &SimulationWorker::threadStopped, this, &SessionController::onWorkerClosing);
    playTimer_.setInterval(kPlaybackTickMs);
    connect(&playTimer_, &QTimer::timeout, this, &SessionController::tick);
}

SessionController::~SessionController() = default;

void SessionController::fail(const QString& message) { Q_EMIT failed(message); }

void SessionController::setMode(Mode mode) {
    mode_ = mode;
    showRecording(mode == Mode::Playback);
}

void SessionController::showRecording(bool recording) {
    // Played-back frames are recordings: the field history (and the plots) keep only the run.
    worker_.history().setPaused(recording);
    Q_EMIT showingRecording(recording);
}

void SessionController::resetClosed() {
    setPlaying(false);
    shared_.reset();
    pendingShared_.reset();
    setMode(Mode::Closed);
    nodes_.clear();
    notes_.clear();
    current_.clear();
    directory_.clear();
    scenario_.clear();
}

void SessionController::onWorkerClosing() {
    // The simulation thread has stopped: what it owned can be finished here.
    if (!shared_) return;
    shared_->playback.reset();
    shared_->history.reset();
    if (Result r = shared_->stopRecording(); !r) fail(QString::fromStdString(r.message));
}

void SessionController::record(const QString& directory, const QString& title) {
    if (!worker_.isReady()) return fail(tr("Open a scenario first."));
    if (mode_ == Mode::Playback) return fail(tr("Branch from the playback to record live."));
    if (!isOneLine(title))
        return fail(tr("A title is one line of text, without control characters."));
    Q_EMIT aboutToSwitch();
    auto next = std::make_shared<Shared>();
    auto out = std::make_shared<SessionSnapshot>();
    const std::string dir = directory.toStdString();
    const std::string scenario = scenarioMainFile(worker_.scenario().toStdString());
    const std::string name = title.isEmpty() ? std::string("run") : title.toStdString();
    auto previous = shared_;
    QPointer<SessionController> self(this);
    worker_.runTask(
        [next, out, previous, dir, scenario, name](Simulator& sim) {
            if (previous) previous->stopRecording();
            if (Result r =
                    Session::create(dir, scenario, std::nullopt, sim.identity(), next->session);
                !r) {
                return r;
            }
            const Nanoseconds t = sim.simulationTime();
            if (Result r = next->startRecording(sim, SessionNode{"0", "", t, t, name}); !r) {
                return r;
            }
            out->nodes = next->session.nodes();
            out->time = t;
            return Result::success();
        },
        [self, next, out, directory](const Result& result) {
            if (!self) return;
            if (!result.ok) {
                // A recording that was running has been ended first: say so.
                if (self->mode_ == Mode::Recording) {
                    self->setMode(Mode::Live);
                    Q_EMIT self->changed();
                }
                return self->fail(QString::fromStdString(result.message));
            }
            self->shared_ = next;
            self->directory_ = QDir(directory).absolutePath();
            self->scenario_ = self->worker_.scenario();
            self->nodes_ = out->nodes;
            self->notes_.clear();
            self->current_ = QStringLiteral("0");
            self->setMode(Mode::Recording);
            self->firstTime_ = self->lastTime_ = self->playbackTime_ = out->time;
            Q_EMIT self->changed();
        });
}

void SessionController::open(const QString& directory) {
    auto next = std::make_shared<Shared>();
    if (Result r = Session::open(directory.toStdString(), next->session); !r) {
        Q_EMIT opened(false, QString::fromStdString(r.message));
        return;
    }
    Q_EMIT aboutToSwitch();
    setPlaying(false);
    current_.clear();
    pending_ = Pending::Open;
    const QString scenario = QString::fromStdString(next->session.scenario());
    directory_ = QDir(directory).absolutePath();
    nodes_ = next->session.nodes();
    notes_.clear();
    for (const SessionNode& n : nodes_) {
        const QString id = QString::fromStdString(n.id);
        notes_[id] = QString::fromStdString(next->session.note(n.id));
    }
    pendingShared_ = next;
    opener_(scenario);
}

void SessionController::close() {
    Q_EMIT aboutToSwitch();
    if (shared_ && worker_.isReady()) {
        auto shared = shared_;
        worker_.runTask(
            [shared](Simulator&) {
                shared->playback.reset();
                shared->history.reset();
                return shared->stopRecording();
            },
            {});
    }
    resetClosed();
    Q_EMIT changed();
}

void SessionController::onLoaded(bool ok) {
    const Pending pending = pending_;
    pending_ = Pending::None;
    if (pending == Pending::None) {
        // Another scenario was opened by the user: the session stays on disk, closed here.
        if (mode_ != Mode::Closed) {
            resetClosed();
            Q_EMIT changed();
        }
        return;
    }
    if (!ok) {
        resetClosed();
        Q_EMIT changed();
        if (pending == Pending::Open) Q_EMIT opened(false, tr("its scenario could not be loaded"));
        return;
    }
    if (pending == Pending::Branch) {
        startBranch();
        return;
    }
    shared_ = std::move(pendingShared_);
    if (worker_.identity() != shared_->session.identity()) {
        const QString message =
            tr("the scenario %1 has changed since this session was recorded (models, fields or "
               "tasks differ)")
                .arg(QString::fromStdString(shared_->session.scenario()));
        resetClosed();
        Q_EMIT changed();
        Q_EMIT opened(false, message);
        return;
    }
    scenario_ = worker_.scenario();
    setMode(Mode::Live);
    Q_EMIT changed();
    Q_EMIT opened(true, QString());
    if (!nodes_.empty()) select(QString::fromStdString(nodes_.front().id));
}

void SessionController::select(const QString& node) {
    if (!shared_ || !worker_.isReady()) return;
    setPlaying(false);
    showRecording(true);  // before the task: its first frame is already a recording
    worker_.hold();       // queued before the task: no instant runs between them
    auto shared = shared_;
    auto out = std::make_shared<SessionSnapshot>();
    const std::string id = node.toStdString();
    const double factor = factor_;
    QPointer<SessionController> self(this);
    // A long node reads many frame chunks before its first frame shows.
    Q_EMIT working(tr("Opening node %1 of the session…").arg(node));
    worker_.runTask(
        [shared, out, id, factor](Simulator& sim) {
            if (Result r = shared->stopRecording(); !r) return r;
            // The new node's history first: if it cannot open, what played before stays.
            auto history = std::make_unique<SessionHistory>();
            if (Result r = history->open(shared->session, id); !r) return r;
            if (history->empty()) return Result::failure("node " + id + " has no frames yet");
            shared->playback.reset();
            shared->history = std::move(history);
            shared->playback = std::make_unique<Playback>(sim, *shared->history);
            shared->playback->setFactor(factor);
            out->first = shared->history->firstTime();
            out->last = shared->history->lastTime();
            if (Result r = shared->playback->seek(out->first); !r) return r;
            out->time = shared->playback->time();
            out->nodes = shared->session.nodes();
            return Result::success();
        },
        [self, out, node](const Result& result) {
            if (!self) return;
            Q_EMIT self->workDone();
            if (!result.ok) {
                // The recording (if any) was ended before the history failed to open.
                self->setMode(self->mode_ == Mode::Recording ? Mode::Live : self->mode_);
                Q_EMIT self->changed();
                return self->fail(QString::fromStdString(result.message));
            }
            self->nodes_ = out->nodes;
            self->current_ = node;
            self->setMode(Mode::Playback);
            self->firstTime_ = out->first;
            self->lastTime_ = out->last;
            self->playbackTime_ = out->time;
            Q_EMIT self->changed();
            Q_EMIT self->playbackMoved(out->time);
        });
}

void SessionController::postSeek(Nanoseconds target, bool relative) {
    if (mode_ != Mode::Playback || seekInFlight_) return;
    seekInFlight_ = true;
    auto shared = shared_;
    auto out = std::make_shared<SessionSnapshot>();
    const double wallSeconds = relative ? double(wallClock_.restart()) * 1e-3 : 0.0;
    QPointer<SessionController> self(this);
    worker_.runTask(
        [shared, out, target, relative, wallSeconds](Simulator&) {
            if (!shared->playback) return Result::failure("no node is played back");
            bool inside = true;
            if (relative) {
                inside = shared->playback->advance(wallSeconds);
            } else if (Result r = shared->playback->seek(target); !r) {
                return r;
            }
            out->time = shared->playback->time();
            return inside ? Result::success() : Result::failure("end");
        },
        [self, out](const Result& result) {
            if (!self) return;
            self->seekInFlight_ = false;
            self->playbackTime_ = out->time;
            if (!result.ok) self->setPlaying(false);  // reached either end of the recording
            Q_EMIT self->playbackMoved(out->time);
            if (self->queuedSeek_) {
                const Nanoseconds next = *self->queuedSeek_;
                self->queuedSeek_.reset();
                self->postSeek(next, false);
            }
        });
}

void SessionController::seek(Nanoseconds t) {
    // A slider dragged across the horizon asks faster than seeks answer: only the latest waits.
    if (seekInFlight_) {
        queuedSeek_ = t;
        return;
    }
    postSeek(t, false);
}

void SessionController::setFactor(double factor) {
    factor_ = factor;
    if (!shared_ || !worker_.isReady()) return;
    auto shared = shared_;
    worker_.runTask(
        [shared, factor](Simulator&) {
            if (shared->playback) shared->playback->setFactor(factor);
            return Result::success();
        },
        {});
}

void SessionController::setPlaying(bool playing) {
    playing = playing && mode_ == Mode::Playback;
    if (playing == playing_) return;
    playing_ = playing;
    if (playing) {
        wallClock_.start();
        playTimer_.start();
    } else {
        playTimer_.stop();
    }
    Q_EMIT changed();
}

void SessionController::tick() {
    if (playing_) postSeek(0, true);
}

void SessionController::stepFrame(int direction) {
    if (mode_ != Mode::Playback) return;
    setPlaying(false);
    auto shared = shared_;
    auto out = std::make_shared<SessionSnapshot>();
    QPointer<SessionController> self(this);
    worker_.runTask(
        [shared, out, direction](Simulator&) {
            if (!shared->playback) return Result::failure("no node is played back");
            const Nanoseconds now = shared->playback->time();
            const auto next = direction > 0 ? shared->history->nextFrameTime(now)
                                            : shared->history->previousFrameTime(now);
            if (next) {
                if (Result r = shared->playback->seek(*next); !r) return r;
            }
            out->time = shared->playback->time();
            return Result::success();
        },
        [self, out](const Result& result) {
            if (!self || !result.ok) return;
            self->playbackTime_ = out->time;
            Q_EMIT self->playbackMoved(out->time);
        });
}

void SessionController::branchHere(const QString& title) {
    if (mode_ != Mode::Playback || !shared_) return fail(tr("Choose a node and a time first."));
    if (!isOneLine(title))
        return fail(tr("A title is one line of text, without control characters."));
    setPlaying(false);
    branchParent_ = current_;
    branchAt_ = playbackTime_;
    branchTitle_ = title;
    pending_ = Pending::Branch;
    pendingShared_ = shared_;
    opener_(scenario_);
}

void SessionController::startBranch() {
    auto shared = std::move(pendingShared_);
    shared_ = shared;
    auto out = std::make_shared<SessionSnapshot>();
    const std::string parentId = branchParent_.toStdString();
    const Nanoseconds at = branchAt_;
    const std::string title =
        branchTitle_.isEmpty() ? "branch of " + parentId : branchTitle_.toStdString();
    QPointer<SessionController> self(this);
    worker_.runTask(
        [shared, out, parentId, at, title](Simulator& sim) {
            const SessionNode* found = shared->session.find(parentId);
            if (!found) return Result::failure("no node " + parentId);
            const SessionNode parent = *found;  // a copy: adding the child reallocates the list
            if (Result r = prepareBranch(shared->session, parent, at, sim); !r) return r;
            SessionNode child{shared->session.nextChildId(parent.id), parent.id, at, at, title};
            if (Result r = shared->startRecording(sim, child); !r) return r;
            out->nodes = shared->session.nodes();
            out->time = sim.simulationTime();
            return Result::success();
        },
        [self, out](const Result& result) {
            if (!self) return;
            if (!result.ok) {
                self->setMode(Mode::Live);
                Q_EMIT self->changed();
                return self->fail(
                    tr("The branch failed: %1").arg(QString::fromStdString(result.message)));
            }
            self->nodes_ = out->nodes;
            self->current_ = QString::fromStdString(out->nodes.back().id);
            self->setMode(Mode::Recording);
            self->firstTime_ = self->lastTime_ = self->playbackTime_ = out->time;
            Q_EMIT self->changed();
        });
}

void SessionController::setTitle(const QString& node, const QString& title) {
    if (!shared_) return;
    if (!isOneLine(title)) {
        fail(tr("A title is one line of text, without control characters."));
        Q_EMIT changed();  // the panel shows the node's title again
        return;
    }
    auto shared = shared_;
    auto out = std::make_shared<SessionSnapshot>();
    const std::string id = node.toStdString();
    const std::string text = title.toStdString();
    QPointer<SessionController> self(this);
    worker_.runTask(
        [shared, out, id, text](Simulator&) {
            const SessionNode* found = shared->session.find(id);
            if (!found) return Result::failure("no node " + id);
            SessionNode renamed = *found;
            renamed.title = text;
            if (Result r = shared->session.saveNode(renamed); !r) return r;
            out->nodes = shared->session.nodes();
            return Result::success();
        },
        [self, out](const Result& result) {
            if (!self) return;
            if (!result.ok) return self->fail(QString::fromStdString(result.message));
            self->nodes_ = out->nodes;
            Q_EMIT self->changed();
        });
}

void SessionController::setNote(const QString& node, const QString& text) {
    if (!shared_) return;
    notes_[node] = text;
    auto shared = shared_;
    const std::string id = node.toStdString();
    const std::string note = text.toStdString();
    QPointer<SessionController> self(this);
    worker_.runTask([shared, id, note](Simulator&) { return shared->session.setNote(id, note); },
                    [self](const Result& result) {
                        if (self && !result.ok) self->fail(QString::fromStdString(result.message));
                    });
}

QString SessionController::note(const QString& node) const {
    const auto it = notes_.find(node);
    return it == notes_.end() ? QString() : it->second;
}

}  // namespace leme::gui
