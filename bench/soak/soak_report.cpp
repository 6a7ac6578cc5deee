// The soak's report: a line every minute (actions by kind, refusals, VmRSS, the worst lateness
// of the GUI timer) and the summary at the end, which also decides the exit status.

#include <QCoreApplication>
#include <QStringList>

#include "app/gui/simulation_worker.h"
#include "bench/soak/soak.h"
#include "bench/soak/soak_measure.h"
#include "kernel/sim_time.h"

using namespace leme::gui;

namespace leme::soak {

namespace {

QString actionsText(const std::map<std::string, int>& actions) {
    // "steer 40 (set 20, force 12, unforce 8)": the kinds, with their outcomes.
    std::map<std::string, std::map<std::string, int>> byKind;
    for (const auto& [key, n] : actions) {
        const auto colon = key.find(':');
        byKind[key.substr(0, colon)][colon == std::string::npos ? "" : key.substr(colon + 1)] += n;
    }
    QStringList parts;
    for (const auto& [kind, outcomes] : byKind) {
        int total = 0;
        QStringList detail;
        for (const auto& [outcome, n] : outcomes) {
            total += n;
            if (!outcome.empty())
                detail << QStringLiteral("%1 %2").arg(QString::fromStdString(outcome)).arg(n);
        }
        parts << QStringLiteral("%1 %2%3")
                     .arg(QString::fromStdString(kind))
                     .arg(total)
                     .arg(detail.isEmpty()
                              ? QString()
                              : QStringLiteral(" (") + detail.join(QStringLiteral(", ")) +
                                    QLatin1Char(')'));
    }
    return parts.join(QStringLiteral("; "));
}

}  // namespace

void Soak::minuteLine() {
    ++minute_;
    sampleMemory();
    if (minute_ == 2) {
        rssMinute2_ = lastRss_;
        heapMinute2_ = lastHeap_;
    }
    auto* app = static_cast<SoakApplication*>(QCoreApplication::instance());
    worst_ = std::max(worst_, minuteWorst_);
    if (minuteWorstOwn_ > worstOwn_) {
        worstOwn_ = minuteWorstOwn_;
        worstAfter_ = minuteWorstAfter_;
        worstAtMinute_ = minute_;
    }
    if (minuteWorst_ >= kStallGoalMs) ++minutesOverGoal_;
    if (minuteWorstOwn_ >= kStallGoalMs) ++minutesOverGoalOwn_;
    const views::SimulationFrame& frame = window_.worker()->frame();
    print(QStringLiteral("minute %1: wall %2 s, sim %3 s, %4 frames, mode %5; actions: %6; "
                         "steering %7 applied, %8 refused (%9 in playback), session refusals %10, "
                         "loads %11; VmRSS %12 MB, heap in use %18 MB; worst lateness %13 ms "
                         "of the workbench's own, %19 ms on the wall clock (after %14; slowest "
                         "event %15 ms, %16); qt warnings %17")
              .arg(minute_)
              .arg(double(wall_.elapsed()) / 1000.0, 0, 'f', 1)
              .arg(QString::fromStdString(formatSeconds(frame.simulationTime)))
              .arg(frames_)
              .arg(inPlayback() ? QStringLiteral("playback")
                   : window_.worker()->state() == SimulatorState::Executing
                       ? QStringLiteral("running")
                       : QStringLiteral("held"))
              .arg(actionsText(minuteActions_))
              .arg(appliedSteers_)
              .arg(refusedSteers_)
              .arg(refusedInPlayback_)
              .arg(sessionFailures_)
              .arg(loads_)
              .arg(double(lastRss_) / 1024.0, 0, 'f', 1)
              .arg(minuteWorstOwn_)
              .arg(minuteWorstAfter_)
              .arg(app->slowestMs)
              .arg(app->slowest)
              .arg(qtWarningCount())
              .arg(double(lastHeap_) / 1024.0, 0, 'f', 1)
              .arg(minuteWorst_));
    minuteActions_.clear();
    frames_ = 0;
    minuteWorst_ = 0;
    minuteWorstOwn_ = 0;
    app->slowestMs = 0;
    app->slowest.clear();
}

void Soak::finish() {
    finished_ = true;
    // The part-minute since the last line counts for the worst.
    worst_ = std::max(worst_, minuteWorst_);
    if (minuteWorstOwn_ > worstOwn_) {
        worstOwn_ = minuteWorstOwn_;
        worstAfter_ = minuteWorstAfter_;
        worstAtMinute_ = minute_ + 1;
    }
    probeTimer_.stop();
    minuteTimer_.stop();
    sampleMemory();
    const long hwm = readStatusKb("VmHWM");
    auto* app = static_cast<SoakApplication*>(QCoreApplication::instance());
    const bool failed = app->failed;
    exitCode_ = failed ? 1 : 0;
    const long growth = rssMinute2_ >= 0 ? lastRss_ - rssMinute2_ : -1;
    print(QStringLiteral("summary: %1 min wall, seed %2, sim %3 s; actions: %4")
              .arg(double(wall_.elapsed()) / 60000.0, 0, 'f', 2)
              .arg(options_.seed)
              .arg(QString::fromStdString(formatSeconds(window_.worker()->frame().simulationTime)))
              .arg(actionsText(totalActions_)));
    print(QStringLiteral("summary: steering %1 applied, %2 refused (%3 in playback); session "
                         "refusals %4; scenario loads %5; unexpected dialogs %6; qt warnings %7; "
                         "kernel errors %8; reopened after the simulation stood for 20 s: %9")
              .arg(appliedSteers_)
              .arg(refusedSteers_)
              .arg(refusedInPlayback_)
              .arg(sessionFailures_)
              .arg(loads_)
              .arg(unexpectedDialogs_)
              .arg(qtWarningCount())
              .arg(kernelErrors_)
              .arg(stuckReopens_));
    print(QStringLiteral("summary: peak VmRSS %1 MB (VmHWM %2 MB), VmRSS at minute 2 %3 MB, at the "
                         "end %4 MB, growth from minute 2 %5")
              .arg(double(peakRss_) / 1024.0, 0, 'f', 1)
              .arg(double(hwm) / 1024.0, 0, 'f', 1)
              .arg(rssMinute2_ >= 0 ? QString::number(double(rssMinute2_) / 1024.0, 'f', 1)
                                    : QStringLiteral("-"))
              .arg(double(lastRss_) / 1024.0, 0, 'f', 1)
              .arg(growth == -1 ? QStringLiteral("- (under 2 minutes)")
                                : QStringLiteral("%1 MB").arg(double(growth) / 1024.0, 0, 'f', 1)));
    print(QStringLiteral("summary: heap in use: peak %1 MB, at minute 2 %2 MB, at the end %3 MB")
              .arg(double(peakHeap_) / 1024.0, 0, 'f', 1)
              .arg(heapMinute2_ >= 0 ? QString::number(double(heapMinute2_) / 1024.0, 'f', 1)
                                     : QStringLiteral("-"))
              .arg(double(lastHeap_) / 1024.0, 0, 'f', 1));
    if (const long free = allocatorFreeKb(); free >= 0) {
        print(QStringLiteral("summary: the allocator's free memory at the end %1 MB; VmRSS once it "
                             "gave that back (malloc_trim) %2 MB")
                  .arg(double(free) / 1024.0, 0, 'f', 1)
                  .arg(double(residentAfterTrimKb()) / 1024.0, 0, 'f', 1));
    }
    print(QStringLiteral("summary: worst GUI timer lateness of the workbench's own %1 ms (minute "
                         "%2, after %3); stall goal %4 ms: %5; minutes over the goal %6. On the "
                         "wall clock, with the machine's waits: worst %7 ms, minutes over %8%9")
              .arg(worstOwn_)
              .arg(worstAtMinute_)
              .arg(worstAfter_)
              .arg(kStallGoalMs)
              .arg(worstOwn_ < kStallGoalMs ? QStringLiteral("within") : QStringLiteral("OVER"))
              .arg(minutesOverGoalOwn_)
              .arg(worst_)
              .arg(minutesOverGoal_)
              .arg(machineWaits_.known()
                       ? QString()
                       : QStringLiteral(" (the machine's waits are not known here)")));
    print(QStringLiteral("summary: %1")
              .arg(failed ? QStringLiteral("FAILED (exception)")
                          : QStringLiteral("no crash, no exception")));
    if (window_.worker()->state() == SimulatorState::Executing) window_.worker()->hold();
    QTimer::singleShot(0, &window_, [this] {
        window_.close();
        QCoreApplication::exit(exitCode_);
    });
}

}  // namespace leme::soak
