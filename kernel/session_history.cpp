#include "kernel/session_history.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "kernel/simulator.h"

namespace leme {

namespace fs = std::filesystem;

Result SessionHistory::open(const Session& session, const std::string& nodeId) {
    const SessionNode* node = session.find(nodeId);
    if (!node) return Result::failure(session.directory() + ": no node " + nodeId);
    segments_.clear();
    fieldPaths_.clear();
    for (const HistorySegment& s : session.history(nodeId, node->end)) {
        std::vector<std::string> paths;
        if (Result r = session.recordedFields(s.node, paths); !r) return r;
        if (fieldPaths_.empty()) fieldPaths_ = paths;
        if (paths != fieldPaths_) {
            return Result::failure("node " + s.node + " records other fields than its parent");
        }
        auto reader = std::make_unique<FrameReader>();
        if (Result r =
                reader->open((fs::path(session.nodeDirectory(s.node)) / "frames.bin").string());
            !r) {
            return r;
        }
        if (!reader->empty()) segments_.push_back({std::move(reader), s.from, s.to});
    }
    return Result::success();
}

Nanoseconds SessionHistory::firstTime() const {
    return std::max(segments_.front().reader->firstTime(), segments_.front().from + 1);
}

Nanoseconds SessionHistory::lastTime() const {
    return std::min(segments_.back().reader->lastTime(), segments_.back().to);
}

std::uint64_t SessionHistory::droppedBytes() const {
    std::uint64_t n = 0;
    for (const auto& s : segments_) n += s.reader->droppedBytes();
    return n;
}

SessionHistory::Segment* SessionHistory::segmentFor(Nanoseconds t) {
    for (auto& s : segments_) {
        if (t <= s.to) return &s;
    }
    return segments_.empty() ? nullptr : &segments_.back();
}

std::optional<std::vector<std::byte>> SessionHistory::frameAt(Nanoseconds t) {
    Segment* s = segmentFor(t);
    if (!s) return std::nullopt;
    auto frame = s->reader->frameAt(std::min(t, s->to));
    // Before a branch's first own frame, the parent's last frame up to the branch time holds.
    if (!frame && s != &segments_.front()) return (s - 1)->reader->frameAt(s->from);
    return frame;
}

std::optional<Nanoseconds> SessionHistory::nextFrameTime(Nanoseconds t) {
    std::optional<Nanoseconds> best;
    for (auto& s : segments_) {
        if (s.to <= t) continue;
        s.reader->forEach(std::max(t + 1, s.from + 1), s.to, [&](const std::byte* frame) {
            Nanoseconds ft;
            std::memcpy(&ft, frame, sizeof ft);
            if (!best || ft < *best) best = ft;
        });
        if (best) return best;
    }
    return best;
}

std::optional<Nanoseconds> SessionHistory::previousFrameTime(Nanoseconds t) {
    if (t <= 0) return std::nullopt;
    auto frame = frameAt(t - 1);
    if (!frame) return std::nullopt;
    Nanoseconds ft;
    std::memcpy(&ft, frame->data(), sizeof ft);
    return ft;
}

Playback::Playback(Simulator& viewer, SessionHistory& history)
    : viewer_(viewer), history_(history) {
    for (const auto& path : history_.fieldPaths()) fields_.push_back(viewer_.findField(path));
}

Result Playback::seek(Nanoseconds t) {
    if (history_.empty()) return Result::failure("nothing recorded");
    t = std::clamp(t, history_.firstTime(), history_.lastTime());
    auto frame = history_.frameAt(t);
    if (!frame) return Result::failure("no frame at t=" + formatSeconds(t));
    std::size_t offset = sizeof(Nanoseconds);
    for (Field* f : fields_) {
        if (!f) return Result::failure("the viewer lacks a recorded field");
        std::memcpy(f->data(), frame->data() + offset, f->byteSize());
        offset += f->byteSize();
    }
    time_ = t;
    viewer_.timeKeeper().setSimulationTime(t);
    return Result::success();
}

bool Playback::advance(double wallSeconds) {
    const auto step = static_cast<Nanoseconds>(std::llround(factor_ * wallSeconds * 1e9));
    const Nanoseconds target = time_ + step;
    const bool inside = target >= history_.firstTime() && target <= history_.lastTime();
    seek(target);
    return inside;
}

}  // namespace leme
