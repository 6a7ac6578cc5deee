#pragma once
// The leme-cli command line (the contract scripts, CI and benchmarks rely on):
//   leme-cli validate SCENARIO
//   leme-cli fields   SCENARIO
//   leme-cli run      SCENARIO [--until SECONDS] [--mode afap|realtime|accelerated:FACTOR]
//                     [--epoch UTC] [--set PATH=VALUE]... [--force PATH=VALUE]...
//                     [--journal FILE] [--record FILE.csv --fields GLOB[,GLOB...] [--every SECONDS]]
//                     [--print-final GLOB[,GLOB...]] [--write-journal FILE]

#include <optional>
#include <string>
#include <vector>

#include "kernel/calendar.h"
#include "kernel/sim_time.h"
#include "kernel/time_keeper.h"

namespace leme::cli {

struct Assignment {
    std::string path;
    std::string value;
    std::string original;  // "PATH=VALUE" as typed, for messages
};

struct Options {
    std::string command;  // validate, fields, run, help
    std::string scenario;
    std::optional<Nanoseconds> until;
    Speed speed;
    std::optional<TaiNanoseconds> epoch;
    std::vector<Assignment> sets;
    std::vector<Assignment> forces;
    std::optional<std::string> journal;
    std::optional<std::string> writeJournal;
    std::optional<std::string> record;
    std::vector<std::string> recordFields;
    Nanoseconds every = 0;
    std::vector<std::string> printFinal;
};

// Returns false with a message on a bad command line.
bool parseOptions(const std::vector<std::string>& args, Options& options, std::string& error);
std::string usage();
std::vector<std::string> splitList(const std::string& text);

}  // namespace leme::cli
