// Simulator: the complete state for snapshots. Field memory and forcing, model-private state
// (IPersist), the scheduler's queue, entry-point counters, adapters, breakpoints, the journal and
// time, in one fixed order.

#include <stdexcept>

#include "kernel/simulator.h"

namespace leme {

namespace {

// FNV-1a, 64 bit: stable across runs and machines (std::hash is not).
struct Fingerprint {
    std::uint64_t value = 1469598103934665603ULL;
    void add(const std::string& text) {
        for (unsigned char c : text) {
            value ^= c;
            value *= 1099511628211ULL;
        }
        add('\n');
    }
    void add(char c) {
        value ^= static_cast<unsigned char>(c);
        value *= 1099511628211ULL;
    }
};

void writeJournalEntries(StateWriter& writer, const std::vector<JournalEntry>& entries) {
    writer.write<std::uint64_t>(entries.size());
    for (const auto& e : entries) writer.writeString(formatJournalEntry(e));
}

std::vector<JournalEntry> readJournalEntries(StateReader& reader) {
    std::vector<JournalEntry> entries(reader.read<std::uint64_t>());
    for (auto& e : entries) {
        std::vector<JournalEntry> one;
        std::string error;
        if (!parseJournal(reader.readString(), "snapshot", one, error) || one.size() != 1) {
            throw std::runtime_error("snapshot: bad journal entry: " + error);
        }
        e = one.front();
    }
    return entries;
}

}  // namespace

std::uint64_t Simulator::identity() const {
    Fingerprint f;
    for (const Model* m : allModels_) f.add(m->path() + ":" + m->typeName());
    for (const Model* m : allModels_) {
        if (const std::string code = m->scenarioCodeHash(); !code.empty()) {
            f.add("code " + m->path() + " " + code);
        }
    }
    for (const Field* field : fields_) {
        f.add(field->path() + ":" + fieldTypeName(field->type(), field->count()));
    }
    for (const auto& task : scheduler_.tasks()) {
        f.add("task " + task->name);
        for (const EntryPoint* ep : task->entryPoints) f.add(ep->path);
    }
    // The wiring too: a snapshot or a session replayed with other links would not be the run
    // that was recorded, though every field would still fit.
    // Links made by steering after Initialise are not the scenario: snapshots carry them.
    // One entry a link, as before links could change: older sessions keep their identity.
    if (linksFrozen_) {
        for (const std::string& link : scenarioLinks_) f.add(link);
    } else {
        for (const FieldLink& link : links_) f.add("link " + link.text());
    }
    return f.value;
}

void Simulator::storeState(StateWriter& w) const {
    w.write(time_.simulationTime());
    w.write(time_.epoch());
    w.write(time_.missionTime());
    w.write(instants_);
    w.write<std::uint64_t>(fields_.size());
    for (const Field* f : fields_) f->storeState(w);
    w.write<std::uint64_t>(allModels_.size());
    for (const Model* m : allModels_) {
        StateWriter own;
        m->store(own);
        w.writeString(m->path());
        w.write<std::uint64_t>(own.bytes().size());
        for (std::byte b : own.bytes()) w.write(b);
        w.write<std::uint64_t>(m->entryPoints().size());
        for (const auto& ep : m->entryPoints()) w.write(ep->runs);
    }
    const auto pending = scheduler_.pending();
    w.write<std::uint64_t>(pending.size());
    for (const ScheduledEvent& e : pending) {
        w.writeString(e.task->name);
        w.write(e.id);
        w.write(e.nextTime);
        w.write(e.period);
        w.write(e.repeat);
    }
    w.write(scheduler_.nextEventId());
    w.write<std::uint64_t>(links_.size());
    for (const FieldLink& link : links_) w.writeString(link.text());
    w.write<std::uint64_t>(adapters_.size());
    for (const auto& a : adapters_) {
        w.writeString(a->spec().toText());
        a->storeState(w);
    }
    breakpoints_.storeState(w);
    writeJournalEntries(w, journal_);
    writeJournalEntries(w, std::vector<JournalEntry>(replay_.begin(), replay_.end()));
}

void Simulator::applyState(StateReader& r) {
    const auto simulationTime = r.read<Nanoseconds>();
    const auto epoch = r.read<TaiNanoseconds>();
    const auto missionTime = r.read<Nanoseconds>();
    time_.setSimulationTime(simulationTime);
    time_.setEpoch(epoch);
    time_.setMissionStart(epoch + simulationTime - missionTime);
    r.read(instants_);
    if (r.read<std::uint64_t>() != fields_.size()) {
        throw std::runtime_error("snapshot: field count differs");
    }
    for (Field* f : fields_) f->restoreState(r);
    if (r.read<std::uint64_t>() != allModels_.size()) {
        throw std::runtime_error("snapshot: model count differs");
    }
    for (Model* m : allModels_) {
        if (r.readString() != m->path()) throw std::runtime_error("snapshot: model order differs");
        std::vector<std::byte> own(r.read<std::uint64_t>());
        for (std::byte& b : own) b = r.read<std::byte>();
        StateReader ownReader(own.data(), own.size());
        m->restore(ownReader);
        if (!ownReader.atEnd())
            throw std::runtime_error("snapshot: " + m->path() + " state has extra bytes");
        if (r.read<std::uint64_t>() != m->entryPoints().size()) {
            throw std::runtime_error("snapshot: entry points of " + m->path() + " differ");
        }
        for (const auto& ep : m->entryPoints()) r.read(ep->runs);
    }
    std::vector<ScheduledEvent> pending(r.read<std::uint64_t>());
    for (ScheduledEvent& e : pending) {
        const std::string taskName = r.readString();
        e.task = scheduler_.findTask(taskName);
        if (!e.task) throw std::runtime_error("snapshot: unknown task " + taskName);
        r.read(e.id);
        r.read(e.nextTime);
        r.read(e.period);
        r.read(e.repeat);
    }
    scheduler_.replacePending(pending, r.read<EventId>());
    std::vector<FieldLink> links(r.read<std::uint64_t>());
    replaceLinks({});
    for (FieldLink& link : links) {
        const std::string text = r.readString();
        const auto arrow = text.find(" -> ");
        if (arrow == std::string::npos) throw std::runtime_error("snapshot: bad link " + text);
        if (Result ok = resolveLink(text.substr(0, arrow), text.substr(arrow + 4), link); !ok) {
            throw std::runtime_error("snapshot: link " + text + ": " + ok.message);
        }
        insertLink(link);
    }
    adapters_.clear();
    const auto adapterCount = r.read<std::uint64_t>();
    for (std::uint64_t i = 0; i < adapterCount; ++i) {
        const std::string text = r.readString();
        std::vector<std::string> words;
        for (std::size_t start = 0; start < text.size();) {
            const std::size_t end = std::min(text.find(' ', start), text.size());
            words.push_back(text.substr(start, end - start));
            start = end + 1;
        }
        AdapterSpec spec;
        std::size_t bad = 0;
        std::string error;
        if (!parseAdapterSpec(words, spec, bad, error))
            throw std::runtime_error("snapshot: " + error);
        adapters_.push_back(std::make_unique<SteeringAdapter>(spec));
        adapters_.back()->restoreState(r);
    }
    breakpoints_.restoreState(r, *this);
    journal_ = readJournalEntries(r);
    const auto replay = readJournalEntries(r);
    replay_.assign(replay.begin(), replay.end());
    if (!r.atEnd()) throw std::runtime_error("snapshot: unexpected bytes at the end");
}

Result Simulator::restoreState(const std::byte* data, std::size_t size) {
    StateWriter backup;
    storeState(backup);
    try {
        StateReader reader(data, size);
        applyState(reader);
        return Result::success();
    } catch (const std::exception& e) {
        try {
            StateReader undo(backup.bytes().data(), backup.bytes().size());
            applyState(undo);  // our own bytes, just written
        } catch (const std::exception& again) {
            logger_.error("Snapshot", std::string("could not put the state back: ") + again.what());
        }
        return Result::failure(e.what());
    }
}

}  // namespace leme
