// leme-cli tree, branch and export: working with a session's history tree.

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/cli_commands.h"
#include "kernel/atomic_file.h"
#include "kernel/csv_recorder.h"
#include "kernel/path_glob.h"
#include "kernel/session_branch.h"
#include "kernel/session_history.h"
#include "kernel/session_recorder.h"
#include "kernel/simulator.h"
#include "kernel/snapshot_file.h"
#ifdef LEME_WITH_HDF5
#include "hdf5io/h5_recorder.h"
#endif

namespace leme::cli {

namespace {

namespace fs = std::filesystem;

bool openSession(const std::string& directory, Session& session) {
    if (Result r = Session::open(directory, session); !r) {
        fail(r.message);
        return false;
    }
    return true;
}

// The session's scenario, checked to be the one the session was recorded with.
std::unique_ptr<Simulator> loadSessionScenario(const Session& session,
                                               const ModelRegistry& registry) {
    auto sim = loadForCli(session.scenario(), session.epoch(), registry);
    if (sim && sim->identity() != session.identity()) {
        fail(session.directory() + ": the scenario " + session.scenario() +
             " has changed since this session was recorded (models, fields or tasks differ)");
        return nullptr;
    }
    return sim;
}

}  // namespace

int commandTree(const Options& options) {
    Session session;
    if (!openSession(options.scenario, session)) return kExitError;
    std::cout << "# node\tparent\tspan_s\ttitle\n";
    for (const SessionNode& n : session.nodes()) {
        std::cout << n.id << '\t' << (n.parent.empty() ? "-" : n.parent) << '\t'
                  << formatSeconds(n.start) << "-" << formatSeconds(n.end) << '\t' << n.title
                  << '\n';
    }
    return 0;
}

int commandBranch(const Options& options, const ModelRegistry& registry) {
    Session session;
    if (!openSession(options.scenario, session)) return kExitError;
    const SessionNode* found = session.find(options.node);
    if (!found) return fail(options.scenario + ": no node " + options.node);
    const SessionNode parentNode = *found;  // a copy: adding the child reallocates the list
    const SessionNode* parent = &parentNode;
    const Nanoseconds at = *options.at;
    auto sim = loadSessionScenario(session, registry);
    if (!sim) return kExitError;
    if (Result r = prepareBranch(session, *parent, at, *sim); !r) return fail(r.message);

    SessionNode child{session.nextChildId(parent->id), parent->id, at, at,
                      options.title.empty() ? "branch of " + parent->id : options.title};
    // The journal and the run options are checked before the node exists: a refused branch
    // leaves the session as it was.
    if (options.journal && !scheduleJournalFile(*sim, *options.journal, at)) return kExitError;
    if (!checkRunOptions(*sim, options)) return kExitError;
    SessionRecorder recorder(*sim, session, child);
    if (Result r = recorder.start(); !r) return fail(r.message);
    Options run = options;
    run.until = options.until.value_or(std::max(parent->end, at));
    const int code = driveRun(*sim, run, &recorder);
    if (code == 0 && !options.note.empty()) recorder.setNote(options.note);
    if (code == 0) {
        std::cerr << "leme-cli: node " << child.id << " branched from " << parent->id
                  << " at t=" << formatSeconds(at) << " s\n";
    }
    return code;
}

int commandExport(const Options& options, const ModelRegistry& registry) {
    Session session;
    if (!openSession(options.scenario, session)) return kExitError;
    SessionHistory history;
    if (Result r = history.open(session, options.node); !r) return fail(r.message);
    auto sim = loadSessionScenario(session, registry);
    if (!sim) return kExitError;

    // Where each recorded field sits in a frame, and which of them the globs choose.
    const auto& recorded = history.fieldPaths();
    std::vector<std::size_t> offsets;
    std::size_t offset = sizeof(Nanoseconds);
    for (const auto& path : recorded) {
        const Field* f = sim->findField(path);
        if (!f) return fail("recorded field " + path + " is not in the scenario");
        offsets.push_back(offset);
        offset += f->byteSize();
    }
    std::vector<const Field*> chosen;
    std::vector<std::size_t> chosenOffsets;
    for (const auto& glob : options.recordFields) {
        bool any = false;
        for (std::size_t i = 0; i < recorded.size(); ++i) {
            if (!globMatch(glob, recorded[i])) continue;
            any = true;
            if (std::find(chosen.begin(), chosen.end(), sim->findField(recorded[i])) !=
                chosen.end()) {
                continue;
            }
            chosen.push_back(sim->findField(recorded[i]));
            chosenOffsets.push_back(offsets[i]);
        }
        // Fields of the scenario the glob names that the session did not record: say which,
        // and how to record them, rather than export less than was asked in silence.
        std::vector<std::string> missing;
        for (const Field* f : sim->fieldsMatching(glob)) {
            if (std::find(recorded.begin(), recorded.end(), f->path()) == recorded.end()) {
                missing.push_back(f->path());
            }
        }
        if (!any && missing.empty()) {
            return fail("--fields: no field matches \"" + glob + "\" (leme-cli fields " +
                        session.scenario() + " lists them)");
        }
        if (missing.empty()) continue;
        std::string names;
        for (std::size_t i = 0; i < missing.size() && i < 3; ++i) {
            names += (i ? ", " : "") + missing[i];
        }
        if (missing.size() > 3) names += " and " + std::to_string(missing.size() - 3) + " more";
        // The root's journal replays its run exactly (as a branch does), so the same run with
        // more fields is one command away; a root restored from a snapshot needs its --restore.
        const SessionNode* root = session.find("0");
        std::string rerun = "leme-cli run " + session.scenario();
        if (session.epoch()) rerun += " --epoch " + formatUtc(*session.epoch());
        if (root && root->start == 0) {
            rerun += " --until " + formatSeconds(root->end) + " --journal " +
                     (fs::path(session.nodeDirectory(root->id)) / "journal.txt").string();
        }
        std::string globs;  // what the session records besides the state fields, and this
        for (const auto& g : session.fieldGlobs()) globs += g + ",";
        const std::string what =
            "\"" + glob + "\" matches " + names + ", which session " + options.scenario +
            " does not record (it records the state fields" +
            (session.fieldGlobs().empty()
                 ? ""
                 : " and --session-fields " + globs.substr(0, globs.size() - 1)) +
            "); to record them, run it again with  " + rerun +
            " --session NEW_DIR --session-fields '" + globs + glob + "'" +
            (options.node == "0" ? "" : ", then branch it as node " + options.node + " was");
        if (!any) return fail("--fields: " + what);
        std::cerr << "leme-cli: warning: --fields: " << what << "; exporting the recorded ones\n";
    }
    // Written beside the target and renamed at the end, as the HDF5 file is: an export killed
    // half way leaves the previous file, not half of a new one.
    std::ofstream out;
    const std::string csvTemporary = options.csv ? temporaryPathFor(*options.csv) : "";
    if (options.csv) {
        out.open(csvTemporary, std::ios::trunc);
        if (!out) return fail("--csv " + *options.csv + ": cannot write");
        out << CsvRecorder::header(chosen) << '\n';
    }
#ifdef LEME_WITH_HDF5
    std::unique_ptr<h5::Recorder> hdf5;  // --h5 FILE: the CSV's columns, in HDF5
    if (options.h5) {
        hdf5 = std::make_unique<h5::Recorder>(chosen, 0);
        if (Result r = hdf5->open(*options.h5,
                                  "leme-cli export " + options.scenario + " --node " + options.node,
                                  session.scenario());
            !r) {
            return fail("--h5 " + r.message);
        }
    }
#else
    if (options.h5) {
        return fail("--h5 " + *options.h5 +
                    ": this leme-cli was built without HDF5 (install libhdf5-dev and build "
                    "again), or export --csv");
    }
#endif
    std::vector<const std::byte*> values(chosen.size());
    std::uint64_t rows = 0;
    history.forEach([&](const std::byte* frame) {
        Nanoseconds t;
        std::memcpy(&t, frame, sizeof t);
        for (std::size_t k = 0; k < chosen.size(); ++k) values[k] = frame + chosenOffsets[k];
        if (options.csv) out << CsvRecorder::row(t, chosen, values) << '\n';
#ifdef LEME_WITH_HDF5
        if (hdf5) hdf5->record(t, values);
#endif
        ++rows;
    });
    if (options.csv) {
        out.close();
        if (!out) {
            std::remove(csvTemporary.c_str());
            return fail("--csv " + *options.csv + ": write failed");
        }
        if (Result r = commitTemporary(csvTemporary, *options.csv); !r) {
            return fail("--csv " + r.message);
        }
    }
#ifdef LEME_WITH_HDF5
    if (hdf5) {
        if (Result r = hdf5->close(); !r) return fail("--h5 " + r.message);
    }
#endif
    if (history.droppedBytes() > 0) {
        std::cerr << "leme-cli: " << history.droppedBytes()
                  << " bytes of an incomplete last chunk were skipped\n";
    }
    std::cerr << "leme-cli: exported " << rows << " frames of node " << options.node << '\n';
    return 0;
}

}  // namespace leme::cli
