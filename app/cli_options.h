#pragma once
// The leme-cli command line (the contract scripts, CI and benchmarks rely on):
//   leme-cli validate SCENARIO
//   leme-cli fields   SCENARIO
//   leme-cli deps     [SCENARIO] PATH     # the fields PATH affects, directly or through links
//   leme-cli describe [SCENARIO] PATH     # everything about one field (the baseline's without
//                                         # SCENARIO)
//   leme-cli run      SCENARIO [--until SECONDS] [--mode afap|realtime|accelerated:FACTOR]
//                     [--epoch UTC] [--set PATH=VALUE]... [--force PATH=VALUE]...
//                     [--unforce PATH]... [--trigger ENTRYPOINT]... [--link 'FROM -> TO']...
//                     [--unlink TO]... [--reschedule 'TASK PERIOD [OFFSET]']...
//                     [--journal FILE] [--record FILE.csv|.h5 --fields GLOB[,GLOB...] [--every
//                     SECONDS]]
//                     [--print-final GLOB[,GLOB...]] [--write-journal FILE]
//                     [--snapshot-at T=FILE]... [--restore FILE] [--break 'PATH OP VALUE']...
//                     [--session DIR [--session-fields GLOB[,GLOB...]]] [--title TEXT]
//                     [--note TEXT] [--snapshot-every S=DIR]
//   leme-cli tree     SESSION
//   leme-cli branch   SESSION --from NODE --at T [--journal FILE] [--until T2] [--title TEXT]
//                     [--note TEXT]
//                     [--print-final GLOB[,GLOB...]]
//   leme-cli export   SESSION --node NODE --fields GLOB[,GLOB...] --csv FILE | --h5 FILE

#include <optional>
#include <string>
#include <vector>

#include "kernel/calendar.h"
#include "kernel/sim_time.h"
#include "kernel/steering_command.h"
#include "kernel/time_keeper.h"

namespace leme::cli {

// A steering option (--set, --force, --unforce, --trigger, --link, --unlink, --reschedule) as
// typed; they apply at time 0 in the order given.
struct SteeringOption {
    std::string flag;      // "--set"
    std::string original;  // its value as typed, for messages
    SteeringCommand command;
};

struct SnapshotAt {
    Nanoseconds time = 0;
    std::string file;
};

struct Options {
    std::string command;   // validate, fields, run, tree, branch, export, help
    std::string scenario;  // or the session folder for tree, branch, export
    std::optional<Nanoseconds> until;
    Speed speed;
    std::optional<TaiNanoseconds> epoch;
    std::optional<std::size_t> threads;  // run --threads N: overrides the scenario's count
    std::vector<SteeringOption> steering;
    std::string fieldPath;  // deps, describe
    std::optional<std::string> journal;
    std::optional<std::string> writeJournal;
    std::optional<std::string> record;
    std::vector<std::string> recordFields;
    Nanoseconds every = 0;
    std::vector<std::string> printFinal;
    std::vector<SnapshotAt> snapshotsAt;
    std::optional<std::string> snapshotAtBreak;  // --snapshot-at break=FILE
    std::optional<std::string> restore;
    std::vector<std::string> breaks;
    std::optional<std::string> session;
    std::vector<std::string> sessionFields;  // recorded besides the state fields
    std::string title;
    std::string note;
    std::optional<Nanoseconds> snapshotEvery;
    std::string snapshotDirectory;
    // branch / export
    std::string node;
    std::optional<Nanoseconds> at;
    std::optional<std::string> csv;
    std::optional<std::string> h5;  // export --h5 FILE (hdf5io/)
};

// Returns false with a message on a bad command line.
bool parseOptions(const std::vector<std::string>& args, Options& options, std::string& error);
std::string usage();
std::vector<std::string> splitList(const std::string& text);

}  // namespace leme::cli
