#pragma once
// The composed recorded history of a session node (its ancestors' frames up to where it branched,
// then its own), for playback, seeks and export. Models do not run: frames are read back exactly.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kernel/frame_file.h"
#include "kernel/session.h"

namespace leme {

class Simulator;
class Field;

class SessionHistory {
  public:
    Result open(const Session& session, const std::string& nodeId);
    const std::vector<std::string>& fieldPaths() const { return fieldPaths_; }
    bool empty() const { return segments_.empty(); }
    Nanoseconds firstTime() const;
    Nanoseconds lastTime() const;
    std::uint64_t droppedBytes() const;

    // The frame at or before t (time first, then the fields of fieldPaths() in order).
    std::optional<std::vector<std::byte>> frameAt(Nanoseconds t);
    // The recorded frame times nearest after / before t (for stepping frame by frame).
    std::optional<Nanoseconds> nextFrameTime(Nanoseconds t);
    std::optional<Nanoseconds> previousFrameTime(Nanoseconds t);

    template <typename Callback>
    void forEach(Callback callback) {
        for (auto& s : segments_) {
            s.reader->forEach(s.from + 1, s.to, callback);
        }
    }

  private:
    struct Segment {
        std::unique_ptr<FrameReader> reader;
        Nanoseconds from;
        Nanoseconds to;
    };
    Segment* segmentFor(Nanoseconds t);
    std::vector<Segment> segments_;
    std::vector<std::string> fieldPaths_;
};

// Replays a history into a simulator that is not running (a viewer): each seek writes the
// recorded values into its state fields, so every view reads them as if live.
class Playback {
  public:
    Playback(Simulator& viewer, SessionHistory& history);

    Result seek(Nanoseconds t);
    // Simulated seconds per wall second; negative plays backward.
    void setFactor(double factor) { factor_ = factor; }
    double factor() const { return factor_; }
    // Moves by factor * wallSeconds, clamped to the recording; false at either end.
    bool advance(double wallSeconds);
    Nanoseconds time() const { return time_; }

  private:
    Simulator& viewer_;
    SessionHistory& history_;
    std::vector<Field*> fields_;
    double factor_ = 1.0;
    Nanoseconds time_ = 0;
};

}  // namespace leme
