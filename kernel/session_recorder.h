#pragma once
// Records a running simulator into a session node: after every instant a frame of every state
// field and of the fields the session's globs choose (what readers see, forced values included),
// a keyframe snapshot every N seconds, the node's journal as commands are applied, and its log.
// A branch records exactly the fields its parent recorded, so their frames compose. Frames are
// compressed and written on a writer thread; the simulation thread only copies bytes.

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "kernel/frame_file.h"
#include "kernel/session.h"

namespace leme {

class Simulator;
class Field;

class SessionRecorder {
  public:
    static constexpr Nanoseconds kDefaultKeyframeEvery = 60 * kNanosecondsPerSecond;

    SessionRecorder(Simulator& simulator, Session& session, SessionNode node,
                    Nanoseconds keyframeEvery = kDefaultKeyframeEvery);
    ~SessionRecorder();

    Result start();
    // Flushes everything and records the node's end time.
    Result finish();
    const SessionNode& node() const { return node_; }
    Result setNote(const std::string& text) { return session_.setNote(node_.id, text); }

    // The state fields, in frame order (a session made without field globs records these).
    static std::vector<const Field*> recordedFields(const Simulator& simulator);
    // The fields a root node records, in the simulator's order: every state field and every
    // field one of `globs` matches. A glob that matches no field is an error.
    static Result fieldsToRecord(const Simulator& simulator, const std::vector<std::string>& globs,
                                 std::vector<const Field*>& fields);

  private:
    void onInstant(Nanoseconds time);
    void appendJournal();
    void writeKeyframe(Nanoseconds time);

    Simulator& simulator_;
    Session& session_;
    SessionNode node_;
    Nanoseconds keyframeEvery_;
    Nanoseconds nextKeyframe_ = 0;
    std::vector<const Field*> fields_;
    std::vector<std::byte> frame_;
    std::unique_ptr<FrameWriter> writer_;
    std::ofstream journal_;
    std::size_t journaled_ = 0;
    std::size_t observer_ = SIZE_MAX;
    std::string directory_;
};

}  // namespace leme
