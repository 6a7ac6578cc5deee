#pragma once
// A sweep file (docs/batch.md, "The sweep file"): the runs of a batch, one statement a line in
// the style of the scenario files, '#' starts a comment. Every error is "file:line:column:
// error: ..." naming the statement and the field.
//
//   scenario ../baseline                          # relative to the sweep file
//   journal  ../fdir/table-6-4.journal            # optional; replayed in every run
//   start    snapshot FILE | session DIR NODE T   # optional: every run starts there
//   until    60                                   # s of simulation time
//   seed     2014                                 # for random parameters
//   runs     10                                   # per point of the grid (default 1)
//   vary PATH list V1, V2, ...                    # the grid: lists and ranges, first slowest
//   vary PATH range FROM TO step STEP | range FROM TO count N
//   vary PATH uniform LOW HIGH | normal MEAN STDDEV     # drawn for each run (Monte Carlo)
//   vary PATH integer LOW HIGH                    # a whole number drawn (a model's noise seed)
//   vary journal list FILE, FILE, ...             # a grid axis of journals (instead of journal)
//   keep final  GLOB[,GLOB...]                    # values at the end of each run
//   keep series GLOB[,GLOB...] every SECONDS      # time series of each run
//
// Run K (0-based) is grid point K / runs, sample K % runs; its random values depend only on
// (seed, K, parameter), never on which process ran it or when (batch/random_draw.h).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kernel/scenario_parser.h"
#include "kernel/sim_time.h"

namespace leme::batch {

// The parameter `vary journal list ...` names: its values are journal files.
inline constexpr const char* kJournalParameter = "journal";

struct SweepParameter {
    enum class Kind { List, Uniform, Normal, Integer };  // a range is expanded into a list
    Kind kind = Kind::List;
    std::string path;                 // a field, or one element of it: "Inst.Field[1]"
    std::vector<std::string> values;  // List: literal texts, as --set takes them (journals:
                                      // the files, relative to the current folder)
    double a = 0;                     // Uniform, Integer: low; Normal: mean
    double b = 0;                     // Uniform, Integer: high; Normal: standard deviation
    SourceLocation where;             // of the path
};

struct SweepStart {
    enum class Kind { Scenario, Snapshot, Session };
    Kind kind = Kind::Scenario;
    std::string file;  // Snapshot: the file; Session: the session folder
    std::string node;  // Session
    Nanoseconds at = 0;
    SourceLocation where;
};

struct SweepKeep {
    std::vector<std::string> globs;
    SourceLocation where;
};

struct Sweep {
    std::string file;
    std::string text;      // the whole file, kept with the results
    std::string scenario;  // resolved against the sweep file's folder ("" from a session)
    SourceLocation scenarioWhere;
    std::optional<std::string> journal;
    SourceLocation journalWhere;
    SweepStart start;
    Nanoseconds until = 0;
    SourceLocation untilWhere;
    std::optional<std::uint64_t> seed;
    std::size_t runsPerPoint = 1;
    std::vector<SweepParameter> parameters;
    SweepKeep final;
    std::optional<SweepKeep> series;
    Nanoseconds seriesEvery = 0;

    std::size_t gridPoints() const;
    std::size_t runCount() const { return gridPoints() * runsPerPoint; }
};

// Reads and checks the file on its own (fields are checked against the scenario later).
bool parseSweepFile(const std::string& path, Sweep& sweep, std::vector<std::string>& errors);

struct ParameterValue {
    std::string path;
    std::string text;  // the literal, exactly as `leme-cli run --set PATH=TEXT` would take it
};
// The parameter values of run `index`, in file order.
std::vector<ParameterValue> runParameters(const Sweep& sweep, std::size_t index);

}  // namespace leme::batch
