#pragma once
// A session folder: the record of a scenario's runs as a history tree (thesis 5.4.1, Fig 5.14).
//
//   session.txt               scenario path, scenario identity, epoch, extra field globs
//   tree.txt                  one line a node: id, parent, start, end, title
//   nodes/ID/fields.txt       the recorded fields (every state field, and those the session's
//                             field globs choose), in frame order: frames describe themselves
//   nodes/ID/frames.bin       chunked, compressed frames (frame_file.h)
//   nodes/ID/keyframes/T.snap snapshots every N seconds, for seeks and branches
//   nodes/ID/journal.txt      the node's own steering journal
//   nodes/ID/log.txt          the node's log
//   nodes/ID/note.txt         the user's note
//
// Node ids follow the thesis: the root is 0, its children 0.1, 0.2, their children 0.1.1, ...
// A child starts at a time t of its parent: its history is the parent's up to t, then its own.

#include <optional>
#include <string>
#include <vector>

#include "kernel/calendar.h"
#include "kernel/journal.h"
#include "kernel/result.h"
#include "kernel/sim_time.h"

namespace leme {

struct SessionNode {
    std::string id;
    std::string parent;  // empty for the root
    Nanoseconds start = 0;
    Nanoseconds end = 0;
    std::string title;
};

// One piece of a node's composed history: frames of `node` with from < time <= to (from = -1
// for the root, so its frame at 0 is included).
struct HistorySegment {
    std::string node;
    Nanoseconds from = -1;
    Nanoseconds to = 0;
};

class Session {
  public:
    // `fieldGlobs`: fields to record besides the state fields (outputs a user plots: modes,
    // flags, sensor outputs), kept in session.txt as "fields GLOB,GLOB"; the root node records
    // them, and every branch records exactly what its parent records.
    static Result create(const std::string& directory, const std::string& scenario,
                         std::optional<TaiNanoseconds> epoch, std::uint64_t identity,
                         Session& session, std::vector<std::string> fieldGlobs = {});
    static Result open(const std::string& directory, Session& session);

    const std::string& directory() const { return directory_; }
    const std::string& scenario() const { return scenario_; }
    std::optional<TaiNanoseconds> epoch() const { return epoch_; }
    std::uint64_t identity() const { return identity_; }
    // The globs of the fields recorded besides the state fields; empty for a session made
    // without them (and for sessions older than the option).
    const std::vector<std::string>& fieldGlobs() const { return fieldGlobs_; }
    const std::vector<SessionNode>& nodes() const { return nodes_; }
    const SessionNode* find(const std::string& id) const;

    std::string nodeDirectory(const std::string& id) const;
    std::string nextChildId(const std::string& parent) const;
    // Adds or updates a node and rewrites tree.txt atomically (durable: fsync before rename).
    Result saveNode(const SessionNode& node, bool durable = true);

    // Root .. node, each segment up to where the next one branches off, the last up to `upTo`.
    std::vector<HistorySegment> history(const std::string& id, Nanoseconds upTo) const;
    // The journal of that composed history, in time order.
    Result composedJournal(const std::string& id, Nanoseconds upTo,
                           std::vector<JournalEntry>& entries) const;
    // The latest keyframe at or before t in the composed history of `id`.
    Result keyframeAtOrBefore(const std::string& id, Nanoseconds t, std::string& path,
                              Nanoseconds& time) const;
    Result recordedFields(const std::string& id, std::vector<std::string>& paths) const;
    // The user's note on a node (free text, nodes/ID/note.txt).
    std::string note(const std::string& id) const;
    Result setNote(const std::string& id, const std::string& text);

  private:
    Result saveTree(bool durable = true) const;
    std::string directory_;
    std::string scenario_;
    std::optional<TaiNanoseconds> epoch_;
    std::uint64_t identity_ = 0;
    std::vector<std::string> fieldGlobs_;
    std::vector<SessionNode> nodes_;
};

}  // namespace leme
