#include "kernel/scenario_parser.h"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "kernel/literal.h"
#include "kernel/scheduler.h"

namespace leme {

std::string formatError(const SourceLocation& where, const std::string& message) {
    return where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
           ": error: " + message;
}

namespace {

namespace fs = std::filesystem;

// Why `path` cannot be read as a scenario file, or "" when it can be opened; `openError` is the
// errno of a failed open, if there was one.
std::string unreadableBecause(const std::string& path, int openError) {
    if (path.empty()) return "the path is empty";
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int e = errno;
        if (e == ENOENT) {
            const fs::path parent = fs::path(path).parent_path();
            std::error_code ec;
            if (!parent.empty() && !fs::exists(parent, ec)) {
                return "no such file or folder (" + parent.string() + " does not exist either)";
            }
            return "no such file or folder";
        }
        if (e == ENOTDIR) {
            for (fs::path up = fs::path(path).parent_path(); !up.empty() && up != up.root_path();
                 up = up.parent_path()) {
                std::error_code ec;
                if (fs::exists(up, ec) && !fs::is_directory(up, ec)) {
                    return up.string() + " is a file, not a folder";
                }
            }
            return "a part of the path is a file, not a folder";
        }
        openError = e;
    } else if (S_ISDIR(st.st_mode)) {
        return "it is a folder, not a file";
    }
    if (openError == 0) return "";
    std::string why = std::generic_category().message(openError);
    if (!why.empty()) why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
    return why;
}

struct Line {
    std::string text;  // without comment
    int number = 0;
    std::size_t indent = 0;
};

class FileParser {
  public:
    FileParser(ParsedScenario& out, std::vector<std::string>& errors,
               std::vector<std::string>& includeStack)
        : out_(out), errors_(errors), stack_(includeStack) {}

    void parse(const std::string& path, const SourceLocation* includedFrom) {
        // The error_code form: a path the system refuses (too long, say) would throw here; it
        // is then compared as written, and opening it below says what is wrong with it.
        std::error_code unresolved;
        const fs::path resolved = fs::weakly_canonical(fs::path(path), unresolved);
        const std::string canonical = unresolved ? path : resolved.string();
        for (const auto& open : stack_) {
            if (open == canonical) {
                error(*includedFrom, "include cycle: " + path + " is already being read");
                return;
            }
        }
        // A folder opens as a stream that reads nothing: refuse it before it passes for empty.
        std::string why = unreadableBecause(path, 0);
        std::ifstream in;
        if (why.empty()) {
            errno = 0;
            in.open(path);
            if (!in) why = unreadableBecause(path, errno != 0 ? errno : EIO);
        }
        if (!why.empty()) {
            if (includedFrom) {
                // A missing include names its path, which says it all.
                error(*includedFrom, "cannot open included file " + path +
                                         (why.rfind("no such file", 0) == 0 ? "" : ": " + why));
            } else {
                errors_.push_back(path + ": error: cannot open scenario file: " + why);
            }
            return;
        }
        stack_.push_back(canonical);
        out_.files.push_back(path);
        file_ = path;
        std::string raw;
        int number = 0;
        std::vector<Line> lines;
        while (std::getline(in, raw)) {
            ++number;
            if (!raw.empty() && raw.back() == '\r') raw.pop_back();
            if (auto hash = commentStart(raw); hash != std::string::npos) raw.erase(hash);
            std::size_t indent = raw.find_first_not_of(" \t");
            if (indent == std::string::npos) continue;
            while (!raw.empty() && (raw.back() == ' ' || raw.back() == '\t')) raw.pop_back();
            lines.push_back({raw, number, indent});
        }
        // The model or task statement that indented lines belong to (an index: the vector grows).
        std::optional<std::size_t> block;
        for (const Line& line : lines) {
            if (line.indent > 0) {
                indented(line, block);
                continue;
            }
            block.reset();
            statement(line, block);
        }
        stack_.pop_back();
    }

  private:
    SourceLocation at(const Line& line, std::size_t column) const {
        return {file_, line.number, static_cast<int>(column) + 1};
    }
    void error(const SourceLocation& where, const std::string& message) {
        errors_.push_back(formatError(where, message));
    }

    // Splits at whitespace from `from`; stops at '=' (returned as its own token).
    std::vector<Token> words(const Line& line, std::size_t from = 0) const {
        std::vector<Token> tokens;
        std::size_t i = from;
        const std::string& s = line.text;
        while (i < s.size()) {
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
            if (i >= s.size()) break;
            const std::size_t start = i;
            if (s[i] == '=') {
                tokens.push_back({"=", at(line, start)});
                break;
            }
            while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '=') ++i;
            tokens.push_back({s.substr(start, i - start), at(line, start)});
        }
        return tokens;
    }

    // Reads "= VALUE" after the tokens; the value runs to the end of the line.
    bool valueAfterEquals(const Line& line, const Token& equals, ScenarioStatement& st) {
        const std::size_t valueStart = static_cast<std::size_t>(equals.where.column);
        LiteralError literalError;
        const std::string rest = line.text.substr(valueStart);
        auto literal = parseLiteral(rest, &literalError);
        const std::size_t skipped = rest.find_first_not_of(" \t");
        st.valueWhere = at(line, valueStart + (skipped == std::string::npos ? 0 : skipped));
        if (!literal) {
            error(at(line, valueStart + literalError.offset), literalError.message);
            return false;
        }
        st.value = *literal;
        return true;
    }

    void indented(const Line& line, std::optional<std::size_t> blockIndex) {
        std::vector<Token> t = words(line);
        if (!blockIndex) {
            error(t.front().where, "indented line outside a model or task block");
            return;
        }
        ScenarioStatement* block = &out_.statements[*blockIndex];
        const std::string blockModel = block->tokens[0].text;
        if (block->kind == ScenarioStatement::Kind::Breakpoint) {
            // The rule is the whole line ("Inst.Field[2] > 0").
            const std::size_t start = line.text.find_first_not_of(" \t");
            block->tokens.push_back({line.text.substr(start), at(line, start)});
            return;
        }
        if (block->kind == ScenarioStatement::Kind::Task) {
            if (t.size() != 1) {
                error(t.size() > 1 ? t[1].where : t[0].where,
                      "expected one entry point (Instance.EntryPoint) per line in a task");
                return;
            }
            block->tokens.push_back(t.front());
            return;
        }
        // A parameter line of a model block: FIELD = VALUE, or Child.FIELD = VALUE. Any other
        // line is a description line, for the model type to read (the loader refuses it with
        // "expected FIELD = VALUE" for a type that takes none).
        if (t.size() < 2 || t[1].text != "=") {
            block->description.push_back(std::move(t));
            return;
        }
        ScenarioStatement st;
        st.kind = ScenarioStatement::Kind::Set;
        st.where = t[0].where;
        Token path = t[0];
        const auto dot = path.text.find('.');
        path.text =
            dot == std::string::npos ? blockModel + "." + path.text : blockModel + "/" + path.text;
        st.tokens.push_back(path);
        if (valueAfterEquals(line, t[1], st)) out_.statements.push_back(std::move(st));
    }

    bool parseTimeToken(const Token& token, Nanoseconds& out) {
        auto value = parseSeconds(token.text);
        if (!value) {
            error(token.where, "expected a time in seconds (like 0.1), got \"" + token.text + "\"");
            return false;
        }
        out = *value;
        return true;
    }

    void statement(const Line& line, std::optional<std::size_t>& block) {
        std::vector<Token> t = words(line);
        const Token& keyword = t.front();
        using Kind = ScenarioStatement::Kind;
        ScenarioStatement st;
        st.where = keyword.where;
        auto expectCount = [&](std::size_t n, const std::string& form) {
            if (t.size() == n) return true;
            error(t.size() > n ? t[n].where : keyword.where, "expected: " + form);
            return false;
        };
        const std::string& k = keyword.text;
        if (k == "include") {
            if (!expectCount(2, "include FILE")) return;
            const fs::path base = fs::path(file_).parent_path();
            const std::string saved = file_;
            parse((base / t[1].text).string(), &t[1].where);
            file_ = saved;
            return;
        }
        if (k == "epoch" || k == "mission_start") {
            if (!expectCount(2, k + " YYYY-MM-DDTHH:MM:SSZ")) return;
            st.kind = k == "epoch" ? Kind::Epoch : Kind::MissionStart;
            st.tokens.push_back(t[1]);
        } else if (k == "model") {
            if (t.size() != 4 || t[2].text != ":") {
                expectCount(99, "model INSTANCE : TYPE");
                return;
            }
            st.kind = Kind::Model;
            st.tokens = {t[1], t[3]};
        } else if (k == "set" || k == "force") {
            if (t.size() < 3 || t[2].text != "=") {
                error(t.size() > 2 ? t[2].where : keyword.where,
                      "expected: " + k + " PATH = VALUE");
                return;
            }
            st.kind = k == "set" ? Kind::Set : Kind::Force;
            st.tokens = {t[1]};
            if (!valueAfterEquals(line, t[2], st)) return;
        } else if (k == "link") {
            if (t.size() != 4 || t[2].text != "->") {
                expectCount(99, "link SOURCE.FIELD -> DESTINATION.FIELD");
                return;
            }
            st.kind = Kind::Link;
            st.tokens = {t[1], t[3]};
        } else if (k == "unlink") {
            if (!expectCount(2, "unlink DESTINATION.FIELD")) return;
            st.kind = Kind::Unlink;
            st.tokens = {t[1]};
        } else if (k == "task") {
            if (!expectCount(2, "task NAME, then one indented entry point per line")) return;
            st.kind = Kind::Task;
            st.tokens = {t[1]};
        } else if (k == "schedule") {
            if (t.size() < 2) {
                expectCount(99, "schedule TASK period SECONDS [offset SECONDS] [repeat N]");
                return;
            }
            st.kind = Kind::Schedule;
            st.tokens = {t[1]};
            bool havePeriod = false;
            for (std::size_t i = 2; i < t.size(); i += 2) {
                if (i + 1 >= t.size()) {
                    error(t[i].where, "\"" + t[i].text + "\" needs a value");
                    return;
                }
                const Token& value = t[i + 1];
                if (t[i].text == "period") {
                    if (!parseTimeToken(value, st.period)) return;
                    if (st.period <= 0) {
                        error(value.where, "period must be greater than zero");
                        return;
                    }
                    havePeriod = true;
                } else if (t[i].text == "offset") {
                    if (!parseTimeToken(value, st.offset)) return;
                    if (st.offset < 0) {
                        error(value.where, "offset must not be negative");
                        return;
                    }
                } else if (t[i].text == "repeat") {
                    auto [p, ec] = std::from_chars(
                        value.text.data(), value.text.data() + value.text.size(), st.repeat);
                    if (ec != std::errc() || p != value.text.data() + value.text.size() ||
                        st.repeat < -1) {
                        error(value.where, "repeat must be -1 (for ever) or a count >= 0");
                        return;
                    }
                } else if (t[i].text == "thread") {
                    auto [p, ec] = std::from_chars(
                        value.text.data(), value.text.data() + value.text.size(), st.thread);
                    if (ec != std::errc() || p != value.text.data() + value.text.size() ||
                        st.thread >= Scheduler::kMaxThreads) {
                        error(value.where, "thread must be a number from 0 to " +
                                               std::to_string(Scheduler::kMaxThreads - 1));
                        return;
                    }
                } else {
                    error(t[i].where, "unknown schedule option \"" + t[i].text +
                                          "\" (expected period, offset, repeat or thread)");
                    return;
                }
            }
            if (!havePeriod && st.repeat != 0) {
                error(keyword.where, "schedule needs a period (or repeat 0 for a single run)");
                return;
            }
        } else if (k == "threads") {
            if (!expectCount(2, "threads COUNT")) return;
            st.kind = Kind::Threads;
            st.tokens = {t[1]};
            const std::string& n = t[1].text;
            auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), st.threads);
            if (ec != std::errc() || p != n.data() + n.size() || st.threads < 1 ||
                st.threads > Scheduler::kMaxThreads) {
                error(t[1].where, "threads must be a count from 1 to " +
                                      std::to_string(Scheduler::kMaxThreads));
                return;
            }
        } else if (k == "adapter") {
            if (t.size() < 4) {
                expectCount(99,
                            "adapter NAME -> FIELD [scale S] [bias B] [min A] [max B] "
                            "[threshold T] [trigger ENTRYPOINT] [inhibited]");
                return;
            }
            st.kind = Kind::Adapter;
            st.tokens.assign(t.begin() + 1, t.end());
        } else if (k == "breakpoint") {
            if (t.size() < 2 || t.size() > 3 ||
                (t.size() == 3 && t[2].text != "any" && t[2].text != "all")) {
                error(t.size() > 2 ? t[2].where : keyword.where,
                      "expected: breakpoint NAME [any|all], then one indented rule per line");
                return;
            }
            st.kind = Kind::Breakpoint;
            st.tokens = {t[1], t.size() == 3 ? t[2] : Token{"any", keyword.where}};
        } else {
            error(keyword.where, "unknown statement \"" + k +
                                     "\" (expected include, epoch, mission_start, model, set, "
                                     "force, link, unlink, task, schedule, threads, adapter or "
                                     "breakpoint)");
            return;
        }
        const bool opensBlock =
            st.kind == Kind::Model || st.kind == Kind::Task || st.kind == Kind::Breakpoint;
        out_.statements.push_back(std::move(st));
        if (opensBlock) block = out_.statements.size() - 1;
    }

    ParsedScenario& out_;
    std::vector<std::string>& errors_;
    std::vector<std::string>& stack_;
    std::string file_;
};

}  // namespace

bool parseScenarioFile(const std::string& path, ParsedScenario& out,
                       std::vector<std::string>& errors) {
    std::vector<std::string> stack;
    const std::size_t before = errors.size();
    FileParser(out, errors, stack).parse(path, nullptr);
    return errors.size() == before;
}

}  // namespace leme
