#pragma once
// The soak's scripted user (bench/soak/README.md): a seeded std::mt19937 picks one thing to do
// every 0.2-1 s of wall time, through the code a user's click runs. The actions are defined by
// kind in soak_steer.cpp, soak_controls.cpp and soak_history.cpp; the loop in soak.cpp; the
// minute lines and the summary in soak_report.cpp.

#include <QElapsedTimer>
#include <QFile>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <QTimer>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "app/gui/history/session_controller.h"
#include "app/gui/main_window.h"
#include "kernel/field.h"
#include "kernel/logger.h"
#include "kernel/sim_time.h"
#include "tests/machine_waits.h"

class QAction;

namespace leme::soak {

constexpr qint64 kProbeMs = 10;      // the GUI timer whose lateness is the stall measurement
constexpr qint64 kStallGoalMs = 50;  // test_gui_stall's goal
constexpr int kMaxBindings = 6;
constexpr int kMaxPlots = 4;
constexpr int kMaxSeriesPerPlot = 9;
constexpr int kKeepSnapshots = 6;
constexpr int kMaxForced = 12;

struct Options {
    double minutes = 30.0;
    unsigned seed = 1;
    QString report;
    QString keep;  // a folder to work in and keep (snapshots, sessions); else a temporary one
    bool with3d = false;
};

class Soak : public QObject {
  public:
    Soak(gui::MainWindow& window, const Options& options, const QString& workDir,
         const QString& scenario)
        : window_(window),
          options_(options),
          work_(workDir),
          scenario_(scenario),
          rng_(options.seed) {
        housekeeping_.setMaxThreadCount(1);  // one folder at a time, as a user's file manager
    }

    void start();
    bool finished() const { return finished_; }
    int exitCode() const { return exitCode_; }

  private:
    using Action = void (Soak::*)();
    struct Kind {
        const char* name;
        int weight;
        Action act;
    };

    // Random helpers.
    double uniform(double a, double b) {
        return std::uniform_real_distribution<double>(a, b)(rng_);
    }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }
    template <class T>
    const T& any(const std::vector<T>& v) {
        return v[std::size_t(pick(int(v.size())))];
    }

    void count(const char* kind, const char* outcome = "done") {
        ++minuteActions_[std::string(kind) +
                         (std::string(outcome) == "done" ? "" : ":" + std::string(outcome))];
        ++totalActions_[std::string(kind) +
                        (std::string(outcome) == "done" ? "" : ":" + std::string(outcome))];
    }

    void scheduleNext();
    void act();
    void keepRunning();
    bool reopenIfStuck(qint64 now);
    void reopen(const QString& why);
    void probe();
    void sampleMemory();
    void minuteLine();
    void finish();
    void print(const QString& line);
    void collectFields();

    // The actions.
    void steerTree();
    void steerConsole();
    void undoRedo();
    void toggleDock();
    void bindWidget();
    void nudgeWidget();
    void plotField();
    void storeSnapshot();
    void restoreSnapshot();
    void recordSession();
    void playBack();
    void branch();
    void runHold();
    void pace();

    // A steering command's words for a random steerable field: action, target, value.
    bool randomCommand(QString& action, QString& target, QString& value);
    QString randomValue(const Field& field, const QString& current, std::optional<int> element);
    // Answers the dialogs an action opens (file, input), and closes any other modal box.
    void answerDialogs();
    QAction* actionByText(const QString& text) const;
    bool inPlayback() const {
        return window_.sessions()->mode() == gui::SessionController::Mode::Playback;
    }

    gui::MainWindow& window_;
    Options options_;
    QString work_;
    QString scenario_;
    std::mt19937 rng_;
    std::vector<const Field*> steerable_;
    std::vector<const Field*> plottable_;
    std::vector<const Field*> bindable_;
    std::set<QString> forced_;
    std::vector<QString> snapshots_;
    std::vector<QString> sessions_;
    // Deletes the sessions no longer open; its destructor waits for them at the end. Never Qt's
    // global pool: Qt's painting puts a large image conversion or scaling there and waits for
    // it, and with that pool's threads deleting folders, paints of the widgets took 80-100 ms.
    QThreadPool housekeeping_;
    int snapshotSerial_ = 0;
    int sessionSerial_ = 0;

    // What the dialogs of the action under way are answered with.
    QString dialogPath_;
    QString dialogText_;
    int dialogChecks_ = 0;
    qint64 modalSinceMs_ = -1;

    QElapsedTimer wall_;
    QElapsedTimer probeClock_;
    QTimer probeTimer_;
    QTimer memoryTimer_;
    QTimer minuteTimer_;
    QTimer dialogTimer_;
    qint64 expected_ = kProbeMs;
    qint64 lastProbe_ = 0;
    // The lateness less the machine's waits (tests/machine_waits.h): the stall goal's figure.
    MachineWaits machineWaits_;
    qint64 minuteWorstOwn_ = 0;
    qint64 worstOwn_ = 0;
    int minutesOverGoalOwn_ = 0;
    qint64 minuteWorst_ = 0;
    QString minuteWorstAfter_;
    qint64 worst_ = 0;
    QString worstAfter_;
    double worstAtMinute_ = 0;
    QString lastAction_ = QStringLiteral("start");
    long peakRss_ = 0;
    long rssMinute2_ = -1;
    long lastRss_ = 0;
    long peakHeap_ = 0;  // heapInUseKb()
    long heapMinute2_ = -1;
    long lastHeap_ = 0;
    int minute_ = 0;
    int minutesOverGoal_ = 0;
    int frames_ = 0;
    int loads_ = 0;
    int refusedSteers_ = 0;
    int refusedInPlayback_ = 0;
    int appliedSteers_ = 0;
    int sessionFailures_ = 0;
    int unexpectedDialogs_ = 0;
    std::map<std::string, int> minuteActions_;
    std::map<std::string, int> totalActions_;
    qint64 resumeAtMs_ = -1;  // held or slowed by the script: back to AFAP then
    qint64 playbackSinceMs_ = -1;
    bool branchPressed_ = false;  // by the script, in this playback
    // The simulated time the script last saw, and when it moved (Soak::reopenIfStuck).
    Nanoseconds lastSimTime_ = -1;
    qint64 simMovedAtMs_ = 0;
    bool runPressed_ = false;  // Run pressed since the time last moved
    int kernelErrors_ = 0;
    int stuckReopens_ = 0;
    QString lastKernelError_;
    bool paceChanged_ = false;
    bool finished_ = false;
    int exitCode_ = 0;
    const bool trace_ = qEnvironmentVariableIsSet("LEME_SOAK_TRACE");  // each action on stderr
    QFile report_;
};

}  // namespace leme::soak
