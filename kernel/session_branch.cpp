#include "kernel/session_branch.h"

#include <algorithm>

#include "kernel/simulator.h"
#include "kernel/snapshot_file.h"

namespace leme {

Result prepareBranch(const Session& session, const SessionNode& parent, Nanoseconds at,
                     Simulator& simulator) {
    if (at > parent.end || (!parent.parent.empty() && at < parent.start)) {
        return Result::failure("t=" + formatSeconds(at) + " s is outside node " + parent.id + " (" +
                               formatSeconds(parent.start) + "-" + formatSeconds(parent.end) +
                               " s)");
    }
    if (simulator.identity() != session.identity()) {
        return Result::failure("the scenario " + session.scenario() +
                               " has changed since this session was recorded");
    }
    std::string keyframe;
    Nanoseconds keyTime = 0;
    if (Result r = session.keyframeAtOrBefore(parent.id, at, keyframe, keyTime); !r) return r;
    if (Result r = restoreSnapshotFile(simulator, keyframe); !r) return r;
    std::vector<JournalEntry> history;
    if (Result r = session.composedJournal(parent.id, at, history); !r) return r;
    std::erase_if(history, [&](const JournalEntry& e) { return e.time <= keyTime; });
    simulator.scheduleJournal(history,
                              session.directory() + ": composed journal of node " + parent.id);
    // Breakpoints may hold the re-run; they do not stop it short of t.
    while (simulator.simulationTime() < at) {
        if (Result r = simulator.run(at); !r)
            return Result::failure("re-running to t: " + r.message);
        simulator.clearLastBreak();
    }
    return Result::success();
}

}  // namespace leme
