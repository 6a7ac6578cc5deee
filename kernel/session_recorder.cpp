#include "kernel/session_recorder.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "kernel/path_glob.h"
#include "kernel/simulator.h"
#include "kernel/snapshot_file.h"

namespace leme {

namespace fs = std::filesystem;

SessionRecorder::SessionRecorder(Simulator& simulator, Session& session, SessionNode node,
                                 Nanoseconds keyframeEvery)
    : simulator_(simulator),
      session_(session),
      node_(std::move(node)),
      keyframeEvery_(keyframeEvery) {}

SessionRecorder::~SessionRecorder() {
    if (observer_ != SIZE_MAX) simulator_.removeInstantObserver(observer_);
}

std::vector<const Field*> SessionRecorder::recordedFields(const Simulator& simulator) {
    std::vector<const Field*> fields;
    for (const Field* f : simulator.fields()) {
        if (f->meta().state) fields.push_back(f);
    }
    return fields;
}

Result SessionRecorder::fieldsToRecord(const Simulator& simulator,
                                       const std::vector<std::string>& globs,
                                       std::vector<const Field*>& fields) {
    for (const auto& glob : globs) {
        if (simulator.fieldsMatching(glob).empty()) {
            return Result::failure("no field matches \"" + glob +
                                   "\" (leme-cli fields SCENARIO lists them)");
        }
    }
    fields.clear();
    for (const Field* f : simulator.fields()) {
        const bool chosen = std::any_of(globs.begin(), globs.end(), [&](const std::string& g) {
            return globMatch(g, f->path());
        });
        if (f->meta().state || chosen) fields.push_back(f);
    }
    return Result::success();
}

Result SessionRecorder::start() {
    // What to record is settled before anything is written: a refusal leaves the session as it
    // was. A root records the state fields and the session's globs; a branch its parent's list.
    if (node_.parent.empty()) {
        if (Result r = fieldsToRecord(simulator_, session_.fieldGlobs(), fields_); !r) return r;
    } else {
        std::vector<std::string> paths;
        if (Result r = session_.recordedFields(node_.parent, paths); !r) return r;
        fields_.clear();
        for (const auto& path : paths) {
            const Field* f = simulator_.findField(path);
            if (!f) {
                return Result::failure("node " + node_.parent + " records " + path +
                                       ", which the scenario no longer has");
            }
            fields_.push_back(f);
        }
    }
    directory_ = session_.nodeDirectory(node_.id);
    std::error_code ec;
    fs::create_directories(fs::path(directory_) / "keyframes", ec);
    if (ec) return Result::failure(directory_ + ": cannot create (" + ec.message() + ")");

    std::string list = "# recorded fields, in frame order (each frame: int64 time, then these)\n";
    std::size_t size = sizeof(Nanoseconds);
    for (const Field* f : fields_) {
        list += f->path() + "\n";
        size += f->byteSize();
    }
    const auto* p = reinterpret_cast<const std::byte*>(list.data());
    if (Result r = writeFileAtomically((fs::path(directory_) / "fields.txt").string(),
                                       {p, p + list.size()});
        !r) {
        return r;
    }
    frame_.resize(size);
    writer_ = std::make_unique<FrameWriter>((fs::path(directory_) / "frames.bin").string(), size);
    if (Result r = writer_->open(); !r) return r;
    journal_.open(fs::path(directory_) / "journal.txt", std::ios::app);
    journal_ << "# time_s  command  path                              value\n";
    // The root's journal starts at the beginning; a branch's only after its start.
    const auto& entries = simulator_.journal();
    journaled_ = 0;
    while (node_.parent.size() && journaled_ < entries.size() &&
           entries[journaled_].time <= node_.start) {
        ++journaled_;
    }
    appendJournal();
    simulator_.logger().openFile((fs::path(directory_) / "log.txt").string());
    nextKeyframe_ = node_.parent.empty() ? 0 : node_.start + 1;
    node_.end = node_.start;
    if (Result r = session_.saveNode(node_); !r) return r;
    observer_ = simulator_.addInstantObserver([this](Nanoseconds t) { onInstant(t); });
    return Result::success();
}

void SessionRecorder::appendJournal() {
    const auto& entries = simulator_.journal();
    for (; journaled_ < entries.size(); ++journaled_) {
        journal_ << formatJournalEntry(entries[journaled_]) << '\n';
    }
    journal_.flush();
}

void SessionRecorder::writeKeyframe(Nanoseconds time) {
    // Keyframes are for seeks and branches; not fsynced, they are rebuilt by a replay if lost.
    const std::string path =
        (fs::path(directory_) / "keyframes" / (formatSeconds(time) + ".snap")).string();
    writeFileAtomically(path, encodeSnapshot(simulator_), false);
    node_.end = time;
    session_.saveNode(node_, false);
}

void SessionRecorder::onInstant(Nanoseconds time) {
    std::memcpy(frame_.data(), &time, sizeof time);
    std::size_t offset = sizeof time;
    for (const Field* f : fields_) {
        const std::size_t element = elementSize(f->elementKind());
        if (!f->anyForced()) {
            std::memcpy(frame_.data() + offset, f->data(), f->byteSize());
        } else {
            for (std::size_t i = 0; i < f->count(); ++i) {
                std::memcpy(frame_.data() + offset + i * element, f->effectiveElement(i), element);
            }
        }
        offset += f->byteSize();
    }
    writer_->add(frame_.data());
    if (simulator_.journal().size() != journaled_) appendJournal();
    if (time >= nextKeyframe_) {
        writeKeyframe(time);
        nextKeyframe_ = (time / keyframeEvery_ + 1) * keyframeEvery_;
    }
    node_.end = time;
}

Result SessionRecorder::finish() {
    if (observer_ != SIZE_MAX) {
        simulator_.removeInstantObserver(observer_);
        observer_ = SIZE_MAX;
    }
    appendJournal();
    Result r = writer_ ? writer_->flush() : Result::success();
    if (!r) return r;
    return session_.saveNode(node_);
}

}  // namespace leme
