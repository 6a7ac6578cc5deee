#include "batch/results_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "hdf5io/h5_file.h"
#include "hdf5io/h5_table.h"
#include "kernel/atomic_file.h"
#include "kernel/literal.h"

namespace leme::batch {

namespace {

namespace fs = std::filesystem;

bool isNumber(const std::string& text) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    return ec == std::errc() && end == text.data() + text.size();
}

double toNumber(const std::string& text) {
    double v = 0;
    std::from_chars(text.data(), text.data() + text.size(), v);
    return v;
}

std::string csvCell(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The /runs table's columns, in order, and how each row fills them.
struct RunsTable {
    std::vector<h5::Column> columns;
    std::vector<bool> parameterIsNumber;
};

RunsTable runsTable(const SweepLayout& layout, const std::vector<RunRecord>& records) {
    RunsTable t;
    t.columns.push_back({"run", false, "", "the run's index K (leme-batch SWEEP --run K)"});
    t.columns.push_back({"status", true, "", "ok, or failed (the reason is in error)"});
    for (std::size_t j = 0; j < layout.parameterColumns.size(); ++j) {
        bool number = true;
        for (const RunRecord& r : records) number = number && isNumber(r.parameters[j].text);
        t.parameterIsNumber.push_back(number);
        h5::Column c = layout.parameterColumns[j];
        c.text = !number;
        c.description = "parameter (vary): " + c.description;
        t.columns.push_back(std::move(c));
    }
    for (h5::Column c : layout.finalColumns) {  // named apart from the parameters already
        c.description = "at the end of the run: " + c.description;
        t.columns.push_back(std::move(c));
    }
    t.columns.push_back({"wall_s", false, "s", "wall-clock time of the run"});
    t.columns.push_back({"error", true, "", "why the run failed (empty when ok)"});
    return t;
}

Result writeHdf5(const std::string& path, const Sweep& sweep, const SweepLayout& layout,
                 const std::vector<RunRecord>& records, const RunsTable& table,
                 const SeriesSource& source) {
    h5::File file;
    if (Result r = file.create(path); !r) return r;
    std::vector<std::string> texts;
    for (const auto& f : layout.scenarioFiles) texts.push_back(readText(f));
    std::vector<Result> results{
        file.setAttribute("/", "created_by", "leme-batch"),
        file.setAttribute("/", "sweep_file", sweep.file),
        file.setAttribute("/", "sweep", sweep.text),
        file.setAttribute("/", "scenario", layout.scenarioFile),
        file.setAttribute("/", "scenario_files", layout.scenarioFiles),
        file.setAttribute("/", "scenario_texts", texts),
        file.setAttribute("/", "until_s", nanosecondsToSeconds(sweep.until)),
        file.setAttribute("/", "start_s", nanosecondsToSeconds(layout.startTime)),
        file.setAttribute("/", "runs", static_cast<double>(records.size()))};
    if (sweep.journal) {
        results.push_back(file.setAttribute("/", "journal_file", *sweep.journal));
        results.push_back(file.setAttribute("/", "journal", readText(*sweep.journal)));
    }
    for (const Result& r : results) {
        if (!r) return r;
    }

    h5::Table runs;
    if (Result r = runs.create(file, "/runs", table.columns); !r) return r;
    std::vector<std::string> parameterNames, finalNames;
    for (const h5::Column& c : layout.parameterColumns) parameterNames.push_back(c.name);
    for (const h5::Column& c : layout.finalColumns) finalNames.push_back(c.name);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const RunRecord& r : records) {
        std::vector<double> numbers{static_cast<double>(r.index)};
        std::vector<std::string> cells{r.ok ? "ok" : "failed"};
        for (std::size_t j = 0; j < r.parameters.size(); ++j) {
            if (table.parameterIsNumber[j]) {
                numbers.push_back(toNumber(r.parameters[j].text));
            } else {
                cells.push_back(r.parameters[j].text);
            }
        }
        for (std::size_t j = 0; j < layout.finalColumns.size(); ++j) {
            numbers.push_back(r.ok ? r.finals[j] : nan);
        }
        numbers.push_back(r.wallSeconds);
        cells.push_back(r.error);
        runs.append(numbers, cells);
    }
    if (Result r = runs.finish(); !r) return r;
    for (const auto& [name, values] :
         {std::pair{"parameter_columns", &parameterNames}, {"final_columns", &finalNames}}) {
        if (Result r = file.setAttribute("/runs", name, *values); !r) return r;
    }
    if (!layout.seriesColumns.empty()) {
        if (Result r = file.createGroup("/series"); !r) return r;
        if (Result r =
                file.setAttribute("/series", "every_s", nanosecondsToSeconds(sweep.seriesEvery));
            !r) {
            return r;
        }
        std::vector<std::vector<double>> rows;
        for (const RunRecord& r : records) {
            if (!r.ok) continue;
            if (Result c = source(r.index, rows); !c) return c;
            char name[32];
            std::snprintf(name, sizeof name, "/series/run_%06zu", r.index);
            h5::Table series;
            if (Result c = series.create(file, name, layout.seriesColumns); !c) return c;
            for (const auto& row : rows) series.append(row);
            if (Result c = series.finish(); !c) return c;
        }
    }
    return file.close();
}

Result writeCsv(const std::string& path, const SweepLayout& layout,
                const std::vector<RunRecord>& records, const RunsTable& table) {
    std::ofstream out(path, std::ios::trunc);
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
        out << (i ? "," : "") << csvCell(table.columns[i].name);
    }
    out << '\n';
    for (const RunRecord& r : records) {
        out << r.index << ',' << (r.ok ? "ok" : "failed");
        for (const ParameterValue& p : r.parameters) out << ',' << csvCell(p.text);
        if (r.ok) {
            for (double v : r.finals) out << ',' << formatDouble(v);
        } else {
            for (std::size_t j = 0; j < layout.finalColumns.size(); ++j) out << ',';
        }
        out << ',' << formatDouble(r.wallSeconds) << ',' << csvCell(r.error) << '\n';
    }
    out.close();
    if (!out) return Result::failure(path + ": write failed");
    return Result::success();
}

// Writes `write(temporary)` then syncs and renames it to `path` (h5::File does so itself).
template <typename Write>
Result atomically(const std::string& path, Write write) {
    const std::string temporary = temporaryPathFor(path);
    if (Result r = write(temporary); !r) {
        std::error_code ec;
        fs::remove(temporary, ec);
        return r;
    }
    return commitTemporary(temporary, path);
}

}  // namespace

Result writeResults(const std::string& directory, const Sweep& sweep, const SweepLayout& layout,
                    const std::vector<RunRecord>& records, const SeriesSource& series) {
    // A record of the same sweep and scenario hash but another width (one a leme-batch built
    // from other model code stored) would be read out of bounds or put under the wrong columns.
    for (const RunRecord& r : records) {
        if (r.parameters.size() != layout.parameterColumns.size() ||
            (r.ok && r.finals.size() != layout.finalColumns.size())) {
            char name[32];
            std::snprintf(name, sizeof name, "%06zu.run", r.index);
            return Result::failure((fs::path(directory) / "runs" / name).string() + ": " +
                                   std::to_string(r.parameters.size()) + " parameters and " +
                                   std::to_string(r.finals.size()) + " final values, the sweep " +
                                   "has " + std::to_string(layout.parameterColumns.size()) +
                                   " and " + std::to_string(layout.finalColumns.size()) +
                                   " (written by another leme-batch? delete it to run it again)");
        }
    }
    const RunsTable table = runsTable(layout, records);
    const std::string h5 = (fs::path(directory) / "results.h5").string();
    const std::string csv = (fs::path(directory) / "summary.csv").string();
    if (Result r = writeHdf5(h5, sweep, layout, records, table, series); !r) return r;
    return atomically(csv,
                      [&](const std::string& p) { return writeCsv(p, layout, records, table); });
}

}  // namespace leme::batch
