#include "batch/sweep.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "batch/random_draw.h"
#include "kernel/field.h"
#include "kernel/literal.h"

namespace leme::batch {

namespace fs = std::filesystem;

std::size_t Sweep::gridPoints() const {
    std::size_t points = 1;
    for (const SweepParameter& p : parameters) {
        if (p.kind == SweepParameter::Kind::List) points *= p.values.size();
    }
    return points;
}

namespace {

std::optional<double> parseNumber(const std::string& text) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

std::optional<std::int64_t> parseInteger(const std::string& text) {
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    constexpr std::int64_t kExact = std::int64_t{1} << 53;  // the draw is made in doubles
    if (ec != std::errc() || end != text.data() + text.size() || v > kExact || v < -kExact) {
        return std::nullopt;
    }
    return v;
}

std::optional<std::uint64_t> parseCount(const std::string& text) {
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return v;
}

std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

class SweepReader {
  public:
    SweepReader(Sweep& sweep, std::vector<std::string>& errors) : s_(sweep), errors_(errors) {}

    void line(const std::string& text, int number) {
        line_ = text;
        number_ = number;
        words_.clear();
        for (std::size_t i = 0; i < text.size();) {
            while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
            if (i >= text.size()) break;
            const std::size_t start = i;
            while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
            words_.push_back({text.substr(start, i - start), at(start)});
        }
        if (words_.empty()) return;
        const std::string& k = words_[0].text;
        if (k == "scenario") return scenario();
        if (k == "journal") return journal();
        if (k == "start") return start();
        if (k == "until") return until();
        if (k == "seed") return seed();
        if (k == "runs") return runs();
        if (k == "vary") return vary();
        if (k == "keep") return keep();
        error(words_[0].where, "unknown statement \"" + k +
                                   "\" (expected scenario, journal, start, until, seed, runs, "
                                   "vary or keep)");
    }

    void finish() {
        const SourceLocation file{s_.file, 1, 1};
        if (s_.start.kind != SweepStart::Kind::Session && s_.scenario.empty()) {
            error(file, "no scenario: expected a line `scenario FOLDER`");
        }
        if (!sawUntil_) error(file, "no until: expected a line `until SECONDS`");
        if (s_.final.globs.empty() && !s_.series) {
            error(file, "nothing kept: expected `keep final GLOB[,GLOB...]`");
        }
        for (const SweepParameter& p : s_.parameters) {
            if (p.kind != SweepParameter::Kind::List && !s_.seed) {
                error(p.where, "vary " + p.path + ": a random parameter needs `seed N`");
                break;
            }
        }
    }

  private:
    struct Word {
        std::string text;
        SourceLocation where;
    };

    SourceLocation at(std::size_t column) const {
        return {s_.file, number_, static_cast<int>(column) + 1};
    }
    void error(const SourceLocation& where, const std::string& message) {
        errors_.push_back(formatError(where, message));
    }
    bool expect(std::size_t n, const std::string& form) {
        if (words_.size() == n) return true;
        error(words_.size() > n ? words_[n].where : words_[0].where, "expected: " + form);
        return false;
    }
    // A path relative to the sweep file's folder.
    std::string relative(const std::string& path) const {
        if (fs::path(path).is_absolute()) return path;
        return (fs::path(s_.file).parent_path() / path).lexically_normal().string();
    }
    // The text after word `i`, to the end of the line.
    std::string restAfter(std::size_t i) const {
        const std::size_t column = static_cast<std::size_t>(words_[i].where.column - 1);
        return line_.substr(column + words_[i].text.size());
    }
    std::optional<Nanoseconds> time(const Word& w, const std::string& what) {
        auto t = parseSeconds(w.text);
        if (!t || *t < 0) {
            error(w.where,
                  what + ": expected a non-negative time in seconds, got \"" + w.text + "\"");
            return std::nullopt;
        }
        return t;
    }
    std::optional<double> number(const Word& w, const std::string& what) {
        auto v = parseNumber(w.text);
        if (!v) error(w.where, what + ": expected a number, got \"" + w.text + "\"");
        return v;
    }
    bool once(bool& seen, const std::string& what) {
        if (seen) {
            error(words_[0].where, what + " is given twice");
            return false;
        }
        seen = true;
        return true;
    }

    void scenario() {
        if (!expect(2, "scenario FOLDER_OR_FILE") || !once(sawScenario_, "scenario")) return;
        s_.scenario = relative(words_[1].text);
        s_.scenarioWhere = words_[1].where;
    }
    void journal() {
        if (!expect(2, "journal FILE") || !once(sawJournal_, "journal")) return;
        for (const SweepParameter& other : s_.parameters) {
            if (other.path == kJournalParameter) {
                error(words_[0].where, "journal: the sweep varies the journal already");
                return;
            }
        }
        s_.journal = relative(words_[1].text);
        s_.journalWhere = words_[1].where;
    }
    void start() {
        if (!once(sawStart_, "start")) return;
        const std::string form = "start snapshot FILE | start session DIR NODE SECONDS";
        if (words_.size() >= 2 && words_[1].text == "snapshot") {
            if (!expect(3, form)) return;
            s_.start = {SweepStart::Kind::Snapshot, relative(words_[2].text), "", 0,
                        words_[2].where};
        } else if (words_.size() >= 2 && words_[1].text == "session") {
            if (!expect(5, form)) return;
            auto t = time(words_[4], "start session");
            if (!t) return;
            s_.start = {SweepStart::Kind::Session, relative(words_[2].text), words_[3].text, *t,
                        words_[2].where};
        } else {
            error(words_.size() > 1 ? words_[1].where : words_[0].where, "expected: " + form);
        }
    }
    void until() {
        if (!expect(2, "until SECONDS") || !once(sawUntil_, "until")) return;
        if (auto t = time(words_[1], "until")) s_.until = *t;
        s_.untilWhere = words_[1].where;
    }
    void seed() {
        if (!expect(2, "seed N") || !once(sawSeed_, "seed")) return;
        if (auto v = parseCount(words_[1].text)) {
            s_.seed = *v;
        } else {
            error(words_[1].where, "seed: expected a whole number, got \"" + words_[1].text + "\"");
        }
    }
    void runs() {
        if (!expect(2, "runs N") || !once(sawRuns_, "runs")) return;
        auto v = parseCount(words_[1].text);
        if (!v || *v < 1 || *v > 100'000'000) {
            error(words_[1].where, "runs: expected a count from 1, got \"" + words_[1].text + "\"");
            return;
        }
        s_.runsPerPoint = static_cast<std::size_t>(*v);
    }

    void vary() {
        const std::string form =
            "vary PATH list V1, V2, ... | range FROM TO step S | range FROM TO count N | "
            "uniform LOW HIGH | normal MEAN STDDEV | integer LOW HIGH";
        if (words_.size() < 3) {
            expect(99, form);
            return;
        }
        SweepParameter p;
        p.path = words_[1].text;
        p.where = words_[1].where;
        if (p.path == kJournalParameter) return varyJournal(std::move(p));
        if (!parseFieldAddress(p.path)) {
            error(p.where, "vary: \"" + p.path + "\" is not a field path (Instance.Field[i])");
            return;
        }
        for (const SweepParameter& other : s_.parameters) {
            if (other.path == p.path) {
                error(p.where, "vary " + p.path + ": this field is varied twice");
                return;
            }
        }
        const std::string& how = words_[2].text;
        const std::string what = "vary " + p.path + " " + how;
        if (how == "list") {
            const std::size_t after =
                static_cast<std::size_t>(words_[2].where.column - 1) + words_[2].text.size();
            if (!listValues(restAfter(2), after, what, p.values)) {
                return;
            }
        } else if (how == "range") {
            if (words_.size() != 7) {
                error(words_[2].where, "expected: vary PATH range FROM TO step S | count N");
                return;
            }
            if (words_[5].text != "step" && words_[5].text != "count") {
                error(words_[5].where,
                      what + ": expected step or count, got \"" + words_[5].text + "\"");
                return;
            }
            auto from = number(words_[3], what + " FROM");
            auto to = number(words_[4], what + " TO");
            if (!from || !to) return;
            if (!rangeValues(*from, *to, what, p.values)) return;
        } else if (how == "integer") {
            if (!expect(5, form)) return;
            auto a = parseInteger(words_[3].text);
            auto b = parseInteger(words_[4].text);
            // The draw scales a 53-bit uniform by HIGH - LOW + 1: beyond 2^53 values some
            // whole numbers could never come out.
            constexpr std::int64_t kSpan = std::int64_t{1} << 53;
            if (!a || !b || *a > *b || *b - *a >= kSpan) {
                error(words_[!a ? 3 : 4].where,
                      what + ": expected whole numbers LOW <= HIGH, fewer than 2^53 apart");
                return;
            }
            p.kind = SweepParameter::Kind::Integer;
            p.a = static_cast<double>(*a);
            p.b = static_cast<double>(*b);
        } else if (how == "uniform" || how == "normal") {
            if (!expect(5, form)) return;
            auto a = number(words_[3], what);
            auto b = number(words_[4], what);
            if (!a || !b) return;
            if (how == "uniform" && !(*a < *b)) {
                error(words_[4].where, what + ": expected LOW < HIGH");
                return;
            }
            if (how == "normal" && !(*b >= 0)) {
                error(words_[4].where, what + ": expected a standard deviation >= 0");
                return;
            }
            p.kind =
                how == "uniform" ? SweepParameter::Kind::Uniform : SweepParameter::Kind::Normal;
            p.a = *a;
            p.b = *b;
        } else {
            error(words_[2].where, "vary " + p.path + ": unknown kind \"" + how +
                                       "\" (expected list, range, uniform, normal or "
                                       "integer)");
            return;
        }
        if (p.kind == SweepParameter::Kind::List && p.values.empty()) {
            error(words_[2].where, what + ": no values");
            return;
        }
        s_.parameters.push_back(std::move(p));
    }

    // `vary journal list A, B`: a grid axis of journal files, one replayed in each run.
    void varyJournal(SweepParameter p) {
        if (words_.size() < 4 || words_[2].text != "list") {
            error(words_.size() > 2 ? words_[2].where : p.where,
                  "expected: vary journal list FILE, FILE, ...");
            return;
        }
        if (sawJournal_) {
            error(p.where,
                  "vary journal: the sweep has a `journal` line too; give one or the other");
            return;
        }
        for (const SweepParameter& other : s_.parameters) {
            if (other.path == p.path) {
                error(p.where, "vary journal is given twice");
                return;
            }
        }
        std::stringstream in(restAfter(2));
        for (std::string file; std::getline(in, file, ',');) {
            if (trimmed(file).empty()) {
                error(words_[2].where, "vary journal list: an empty file name");
                return;
            }
            p.values.push_back(relative(trimmed(file)));
        }
        s_.parameters.push_back(std::move(p));
    }

    // "V1, V2, ...": commas inside brackets or quotes belong to the value.
    bool listValues(const std::string& text, std::size_t column, const std::string& what,
                    std::vector<std::string>& values) {
        std::size_t depth = 0;
        bool quoted = false;
        std::size_t start = 0;
        for (std::size_t i = 0; i <= text.size(); ++i) {
            const char c = i < text.size() ? text[i] : ',';
            if (c == '"') quoted = !quoted;
            if (quoted) continue;
            if (c == '[') ++depth;
            if (c == ']' && depth > 0) --depth;
            if (c != ',' || depth > 0) continue;
            const std::string raw = text.substr(start, i - start);
            const std::string item = trimmed(raw);
            const std::size_t lead = std::min(raw.find_first_not_of(" \t"), raw.size());
            LiteralError why;
            if (item.empty() || !parseLiteral(item, &why)) {
                error(at(column + start + lead),
                      what + ": value " + std::to_string(values.size() + 1) + " \"" + item +
                          "\": " + (item.empty() ? "empty" : why.message));
                return false;
            }
            values.push_back(item);
            start = i + 1;
        }
        if (quoted) {  // else the loop above never reached the last value's comma
            const std::size_t lead = std::min(text.find_first_not_of(" \t", start), text.size());
            error(at(column + lead), what + ": a quote that is not closed");
            return false;
        }
        return true;
    }

    bool rangeValues(double from, double to, const std::string& what,
                     std::vector<std::string>& values) {
        const Word& by = words_[6];
        if (words_[5].text == "count") {
            auto n = parseCount(by.text);
            if (!n || *n < 1 || *n > 1'000'000) {
                error(by.where, what + " count: expected a count from 1, got \"" + by.text + "\"");
                return false;
            }
            for (std::uint64_t i = 0; i < *n; ++i) {
                const double v = *n == 1 ? from
                                         : from + (to - from) * static_cast<double>(i) /
                                                      static_cast<double>(*n - 1);
                values.push_back(formatDouble(v));
            }
            return true;
        }
        auto step = number(by, what + " step");
        if (!step) return false;
        if (!(*step > 0) || to < from) {
            error(by.where, what + ": expected FROM <= TO and a step > 0");
            return false;
        }
        // FROM + i STEP, not a running sum, so no rounding accumulates; TO is kept when a step
        // lands on it within rounding.
        const double last = (to - from) / *step * (1 + 1e-12) + 1e-12;
        if (last > 1'000'000) {
            error(by.where, what + ": more than a million values");
            return false;
        }
        for (std::uint64_t i = 0; static_cast<double>(i) <= last; ++i) {
            values.push_back(formatDouble(from + static_cast<double>(i) * *step));
        }
        return true;
    }

    void keep() {
        if (words_.size() < 3 || (words_[1].text != "final" && words_[1].text != "series")) {
            expect(99, "keep final GLOB[,GLOB...] | keep series GLOB[,GLOB...] every SECONDS");
            return;
        }
        SweepKeep k;
        k.where = words_[2].where;
        std::string globs = restAfter(1);
        if (words_[1].text == "series") {
            if (words_.size() < 5 || words_[words_.size() - 2].text != "every") {
                error(words_.back().where, "expected: keep series GLOB[,GLOB...] every SECONDS");
                return;
            }
            auto every = time(words_.back(), "keep series every");
            if (!every) return;
            if (*every <= 0) {
                error(words_.back().where, "keep series every: expected a time > 0");
                return;
            }
            if (s_.series) {
                error(words_[0].where, "keep series is given twice");
                return;
            }
            s_.seriesEvery = *every;
            globs = line_.substr(static_cast<std::size_t>(words_[2].where.column - 1),
                                 static_cast<std::size_t>(words_[words_.size() - 2].where.column -
                                                          words_[2].where.column));
        }
        std::stringstream in(globs);
        for (std::string g; std::getline(in, g, ',');) {
            if (!trimmed(g).empty()) k.globs.push_back(trimmed(g));
        }
        if (k.globs.empty()) {
            error(k.where, "keep " + words_[1].text + ": expected GLOB[,GLOB...]");
            return;
        }
        if (words_[1].text == "series") {
            s_.series = std::move(k);
        } else {
            if (!s_.final.globs.empty()) {
                error(words_[0].where, "keep final is given twice");
                return;
            }
            s_.final = std::move(k);
        }
    }

    Sweep& s_;
    std::vector<std::string>& errors_;
    std::string line_;
    int number_ = 0;
    std::vector<Word> words_;
    bool sawScenario_ = false, sawJournal_ = false, sawStart_ = false, sawUntil_ = false,
         sawSeed_ = false, sawRuns_ = false;
};

}  // namespace

bool parseSweepFile(const std::string& path, Sweep& sweep, std::vector<std::string>& errors) {
    sweep = Sweep{};
    sweep.file = path;
    std::ifstream in(path);
    if (!in || fs::is_directory(path)) {
        errors.push_back(path + ": error: cannot open sweep file");
        return false;
    }
    std::stringstream whole;
    whole << in.rdbuf();
    sweep.text = whole.str();
    SweepReader reader(sweep, errors);
    std::stringstream lines(sweep.text);
    int number = 0;
    for (std::string raw; std::getline(lines, raw);) {
        ++number;
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        if (auto hash = commentStart(raw); hash != std::string::npos) raw.erase(hash);
        reader.line(raw, number);
    }
    reader.finish();
    // Checked factor by factor: the product of a few long lists overflows std::size_t, and a
    // wrapped count would pass the limit.
    constexpr std::size_t kMaxRuns = 100'000'000;
    std::size_t runs = sweep.runsPerPoint;
    for (const SweepParameter& p : sweep.parameters) {
        if (errors.empty() && p.kind == SweepParameter::Kind::List) {
            runs = p.values.size() > kMaxRuns / runs ? kMaxRuns + 1 : runs * p.values.size();
        }
    }
    if (errors.empty() && runs > kMaxRuns) {
        errors.push_back(path +
                         ": error: more than 100 000 000 runs (the lists' sizes times runs)");
    }
    return errors.empty();
}

std::vector<ParameterValue> runParameters(const Sweep& sweep, std::size_t index) {
    std::vector<ParameterValue> values;
    // Mixed radix over the grid's lists, the last list fastest.
    std::size_t point = index / sweep.runsPerPoint;
    std::vector<std::size_t> choice(sweep.parameters.size(), 0);
    for (std::size_t j = sweep.parameters.size(); j-- > 0;) {
        const SweepParameter& p = sweep.parameters[j];
        if (p.kind != SweepParameter::Kind::List) continue;
        choice[j] = point % p.values.size();
        point /= p.values.size();
    }
    for (std::size_t j = 0; j < sweep.parameters.size(); ++j) {
        const SweepParameter& p = sweep.parameters[j];
        const std::uint64_t seed = sweep.seed.value_or(0);
        switch (p.kind) {
            case SweepParameter::Kind::List:
                values.push_back({p.path, p.values[choice[j]]});
                break;
            case SweepParameter::Kind::Uniform:
                values.push_back(
                    {p.path, formatDouble(p.a + (p.b - p.a) * uniformDraw(seed, index, j, 0))});
                break;
            case SweepParameter::Kind::Normal:
                values.push_back({p.path, formatDouble(p.a + p.b * normalDraw(seed, index, j))});
                break;
            case SweepParameter::Kind::Integer: {
                // LOW + floor(u (HIGH - LOW + 1)): each whole number equally likely.
                const double span = p.b - p.a + 1;
                const auto k = static_cast<std::int64_t>(
                    std::min(std::floor(uniformDraw(seed, index, j, 0) * span), span - 1));
                values.push_back({p.path, std::to_string(static_cast<std::int64_t>(p.a) + k)});
                break;
            }
        }
    }
    return values;
}

}  // namespace leme::batch
