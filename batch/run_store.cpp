#include "batch/run_store.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kernel/snapshot_file.h"

namespace leme::batch {

namespace fs = std::filesystem;

RunStore::RunStore(std::string directory, std::uint64_t sweepHash)
    : directory_(std::move(directory)), hash_(sweepHash) {}

std::string RunStore::fileOf(std::size_t index) const {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.run", index);
    return (fs::path(directory_) / "runs" / name).string();
}

namespace {
bool readText(const std::string& path, std::string& text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
    return true;
}
}  // namespace

Result RunStore::open(std::size_t runCount, std::vector<std::string>& warnings) {
    have_.assign(runCount, 0);
    stored_ = 0;
    std::error_code ec;
    fs::create_directories(fs::path(directory_) / "runs", ec);
    if (ec) return Result::failure(directory_ + "/runs: " + ec.message());
    for (const auto& entry : fs::directory_iterator(fs::path(directory_) / "runs", ec)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".run") continue;  // a .tmp a kill left: ignored
        std::string text, error;
        RunRecord record;
        if (!readText(entry.path().string(), text) ||
            !decodeRunRecord(text, hash_, record, error)) {
            if (error.rfind("a run of another sweep", 0) == 0) {
                return Result::failure(
                    entry.path().string() + ": " + error +
                    "; the sweep, its scenario or its journal changed since this folder was "
                    "written, or the sweep file was given by another path (the hash covers the "
                    "files' paths): use another --out, or delete " +
                    directory_ + "/runs to start over");
            }
            warnings.push_back(entry.path().string() + ": " + error + "; it runs again");
            continue;
        }
        if (record.index >= runCount || fileOf(record.index) != entry.path().string()) {
            warnings.push_back(entry.path().string() + ": not a run of this sweep; ignored");
            continue;
        }
        if (!have_[record.index]) ++stored_;
        have_[record.index] = 1;
    }
    if (ec) return Result::failure(directory_ + "/runs: " + ec.message());
    return Result::success();
}

Result RunStore::store(const RunRecord& record) {
    RunRecord decoded;
    return storeEncoded(encodeRunRecord(record, hash_), record.index, decoded);
}

Result RunStore::storeEncoded(const std::string& text, std::size_t expected, RunRecord& decoded) {
    std::string error;
    if (!decodeRunRecord(text, hash_, decoded, error)) {
        return Result::failure("a worker sent a bad record for run " + std::to_string(expected) +
                               ": " + error);
    }
    if (decoded.index != expected || decoded.index >= have_.size()) {
        return Result::failure("a worker sent run " + std::to_string(decoded.index) +
                               " when it was given run " + std::to_string(expected));
    }
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    // Not fsync'd: a killed process loses nothing the kernel has; a power cut costs some runs,
    // which the next start runs again.
    if (Result r = writeFileAtomically(fileOf(decoded.index), {p, p + text.size()}, false); !r) {
        return r;
    }
    if (!have_[decoded.index]) ++stored_;
    have_[decoded.index] = 1;
    return Result::success();
}

Result RunStore::read(std::size_t index, RunRecord& record) const {
    std::string text, error;
    if (!readText(fileOf(index), text)) return Result::failure(fileOf(index) + ": missing");
    if (!decodeRunRecord(text, hash_, record, error)) {
        return Result::failure(fileOf(index) + ": " + error);
    }
    return Result::success();
}

Result RunStore::readAll(std::vector<RunRecord>& records) const {
    records.clear();
    for (std::size_t i = 0; i < have_.size(); ++i) {
        RunRecord record;
        if (Result r = read(i, record); !r) return r;
        record.series.clear();
        record.series.shrink_to_fit();
        records.push_back(std::move(record));
    }
    return Result::success();
}

}  // namespace leme::batch
