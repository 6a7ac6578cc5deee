// Simulator: the topology a user can steer while running. Links (whole fields or one element
// each), the dependencies the models declare, the rescheduling of tasks; and what models show
// viewers by inspection.

#include <algorithm>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "kernel/simulator.h"

namespace leme {

namespace {

// "B.Y" -> model path "B"; "Parent/Child.Y" -> "Parent/Child".
std::string ownerPath(const std::string& fieldPath) {
    return fieldPath.substr(0, fieldPath.rfind('.'));
}

std::string describeType(const Field& f) { return fieldTypeName(f.type(), f.count()); }

}  // namespace

// ------------------------------------------------------------------------------------- links

Result Simulator::resolveLink(const std::string& sourceText, const std::string& destinationText,
                              FieldLink& out) const {
    const auto from = parseFieldAddress(sourceText);
    const auto to = parseFieldAddress(destinationText);
    if (!from) return Result::failure("bad field path " + sourceText);
    if (!to) return Result::failure("bad field path " + destinationText);
    Field* source = findField(from->path);
    Field* destination = findField(to->path);
    if (!source) return Result::failure("unknown field " + from->path);
    if (!destination) return Result::failure("unknown field " + to->path);
    if (source->meta().kind != FieldKind::Output) {
        return Result::failure("link source " + from->path + " is an " +
                               fieldKindName(source->meta().kind) + ", not an output");
    }
    if (destination->meta().kind != FieldKind::Input) {
        return Result::failure("link destination " + to->path + " is an " +
                               fieldKindName(destination->meta().kind) + ", not an input");
    }
    auto badElement = [](const Field& f, std::size_t e) {
        return e >= f.count() || f.count() == 1;
    };
    if (from->element && badElement(*source, *from->element)) {
        return Result::failure(sourceText + ": element does not exist (" + describeType(*source) +
                               ")");
    }
    if (to->element && badElement(*destination, *to->element)) {
        return Result::failure(destinationText + ": element does not exist (" +
                               describeType(*destination) + ")");
    }
    FieldLink link{source, destination};
    if (from->element || to->element) {
        // One element each: a scalar stands for its only element.
        const bool fromOne = from->element || source->count() == 1;
        const bool toOne = to->element || destination->count() == 1;
        if (!fromOne || !toOne || source->elementKind() != destination->elementKind()) {
            return Result::failure("cannot link " + sourceText + " (" + describeType(*source) +
                                   ") to " + destinationText + " (" + describeType(*destination) +
                                   "): an element links to one element of the same kind");
        }
        link.sourceElement = from->element.value_or(0);
        link.destinationElement = to->element.value_or(0);
        link.count = 1;
    } else if (source->type() != destination->type() || source->count() != destination->count()) {
        return Result::failure("cannot link " + from->path + " (" + describeType(*source) +
                               ") to " + to->path + " (" + describeType(*destination) + ")");
    }
    for (const FieldLink& existing : links_) {
        if (existing.destination != destination) continue;
        if (link.wholeField() || existing.wholeField() ||
            existing.destinationElement == link.destinationElement) {
            return Result::failure(destinationText + " is already linked from " +
                                   existing.text().substr(0, existing.text().find(" -> ")) +
                                   "; unlink it first");
        }
    }
    out = link;
    return Result::success();
}

void Simulator::insertLink(const FieldLink& link) {
    ++linksRevision_;
    scheduler_.topologyChanged();  // which tasks wait for which follows the links
    links_.push_back(link);
    findModel(ownerPath(link.destination->path()))->addIncomingLink(link);
}

Result Simulator::addLink(const std::string& sourcePath, const std::string& destinationPath) {
    FieldLink link;
    if (Result r = resolveLink(sourcePath, destinationPath, link); !r) return r;
    insertLink(link);
    return Result::success();
}

Result Simulator::resolveUnlink(const std::string& destinationText) const {
    const auto to = parseFieldAddress(destinationText);
    if (!to) return Result::failure("bad field path " + destinationText);
    const Field* destination = findField(to->path);
    if (!destination) return Result::failure("unknown field " + to->path);
    for (const FieldLink& l : links_) {
        if (l.destination != destination) continue;
        if (!to->element || (!l.wholeField() && l.destinationElement == *to->element)) {
            return Result::success();
        }
        if (l.wholeField()) {
            return Result::failure(destinationText + " is linked as a whole (" + l.text() +
                                   "); unlink " + to->path);
        }
    }
    return Result::failure(destinationText + " is not linked");
}

Result Simulator::removeLinkTo(const std::string& destinationText) {
    if (Result r = resolveUnlink(destinationText); !r) return r;
    const auto to = parseFieldAddress(destinationText);
    const Field* destination = findField(to->path);
    ++linksRevision_;
    scheduler_.topologyChanged();  // which tasks wait for which follows the links
    std::erase_if(links_, [&](const FieldLink& l) {
        return l.destination == destination &&
               (!to->element || (!l.wholeField() && l.destinationElement == *to->element));
    });
    findModel(ownerPath(to->path))->removeIncomingLinks(destination, to->element);
    return Result::success();
}

const FieldLink* Simulator::linkTo(const Field* destination) const {
    for (const auto& link : links_) {
        if (link.destination == destination) return &link;
    }
    return nullptr;
}

void Simulator::replaceLinks(const std::vector<FieldLink>& links) {
    ++linksRevision_;
    scheduler_.topologyChanged();  // which tasks wait for which follows the links
    for (const FieldLink& l : links_) {
        findModel(ownerPath(l.destination->path()))->removeIncomingLinks(l.destination, {});
    }
    links_.clear();
    for (const FieldLink& l : links) insertLink(l);
}

// -------------------------------------------------------------------------------- inspection

bool Simulator::inspect(const std::string& topic, InspectionTable& table) const {
    for (const Model* model : allModels_) {
        const auto* inspectable = dynamic_cast<const Inspectable*>(model);
        if (inspectable && inspectable->inspect(topic, table)) return true;
    }
    return false;
}

// ------------------------------------------------------------------------------ dependencies

void Simulator::resolveDependencies() {
    declaredEdges_.clear();
    for (const Model* model : allModels_) {
        for (const DeclaredDependency& d : model->declaredDependencies()) {
            const Field* output = model->findRelativeField(d.output);
            if (!output) {
                throw std::logic_error(model->path() + ": declared dependency of unknown field " +
                                       d.output);
            }
            for (const std::string& name : d.sources) {
                const Field* source = model->findRelativeField(name);
                if (!source) {
                    throw std::logic_error(model->path() + ": " + d.output +
                                           " is declared to depend on unknown field " + name);
                }
                declaredEdges_.emplace_back(source, output);
            }
        }
    }
}

namespace {

// The fields at the other end of `field`'s edges: downstream (what it feeds) or upstream.
std::vector<const Field*> neighbours(
    const Field& field, bool downstream,
    const std::vector<std::pair<const Field*, const Field*>>& declared,
    const std::vector<FieldLink>& links) {
    std::vector<const Field*> out;
    auto add = [&](const Field* from, const Field* to) {
        const Field* near = downstream ? from : to;
        const Field* far = downstream ? to : from;
        if (near == &field && std::find(out.begin(), out.end(), far) == out.end()) {
            out.push_back(far);
        }
    };
    for (const auto& [source, output] : declared) add(source, output);
    for (const FieldLink& l : links) add(l.source, l.destination);
    return out;
}

}  // namespace

std::vector<const Field*> Simulator::directDependents(const Field& field) const {
    return neighbours(field, true, declaredEdges_, links_);
}

std::vector<const Field*> Simulator::directSources(const Field& field) const {
    return neighbours(field, false, declaredEdges_, links_);
}

std::vector<const Field*> Simulator::affectedBy(const Field& field) const {
    // The graph's edges once, so the walk costs the edges plus what it reaches.
    std::unordered_map<const Field*, std::vector<const Field*>> dependents;
    for (const auto& [source, output] : declaredEdges_) dependents[source].push_back(output);
    for (const FieldLink& l : links_) dependents[l.source].push_back(l.destination);
    std::vector<const Field*> order;
    std::set<const Field*> seen{&field};
    std::deque<const Field*> next{&field};
    while (!next.empty()) {
        const Field* f = next.front();
        next.pop_front();
        for (const Field* d : dependents[f]) {
            if (seen.insert(d).second) {
                order.push_back(d);
                next.push_back(d);
            }
        }
    }
    return order;
}

// -------------------------------------------------------------------------------- scheduling

Result Simulator::findTaskNamed(const std::string& name, const Task*& task) const {
    task = nullptr;
    for (const auto& t : scheduler_.tasks()) {
        if (t->name == name) task = t.get();
    }
    if (!task) {
        // A model's name stands for the one task that runs its entry points and nothing else.
        if (const Model* model = findModel(name)) {
            for (const auto& t : scheduler_.tasks()) {
                const bool all =
                    !t->entryPoints.empty() &&
                    std::all_of(t->entryPoints.begin(), t->entryPoints.end(),
                                [&](const EntryPoint* ep) { return ep->owner == model; });
                if (!all) continue;
                if (task) {
                    return Result::failure("model " + name +
                                           " runs in more than one task; name the task");
                }
                task = t.get();
            }
            if (!task) {
                return Result::failure("model " + name +
                                       " has no task of its own; name the task that runs it");
            }
        } else {
            return Result::failure("unknown task " + name);
        }
    }
    return Result::success();
}

Result Simulator::resolveAssign(const SteeringCommand& command, Resolved& out) const {
    const Task* task = nullptr;
    if (Result r = findTaskNamed(command.target, task); !r) return r;
    if (command.thread >= Scheduler::kMaxThreads) {
        return Result::failure("assign " + task->name + ": thread " +
                               std::to_string(command.thread) + " is beyond the last one, " +
                               std::to_string(Scheduler::kMaxThreads - 1));
    }
    out.taskName = task->name;
    return Result::success();
}

Result Simulator::resolveReschedule(const SteeringCommand& command, Resolved& out) const {
    if (command.period <= 0 || command.offset < 0) {
        return Result::failure("reschedule " + command.target +
                               ": the period must be > 0 and the offset >= 0");
    }
    const Task* task = nullptr;
    if (Result r = findTaskNamed(command.target, task); !r) return r;
    const ScheduledEvent* event = nullptr;
    for (const ScheduledEvent& e : scheduler_.pending()) {
        if (e.task != task) continue;
        if (event) {
            return Result::failure("task " + task->name +
                                   " is scheduled more than once; cannot reschedule it as one");
        }
        event = scheduler_.find(e.id);
    }
    if (!event) return Result::failure("task " + task->name + " is not scheduled");
    if (event->repeat == 0) {
        return Result::failure("task " + task->name +
                               " runs once more only; nothing to reschedule");
    }
    // The new times are offset + k * period, from the instant the command first affects on.
    const Nanoseconds from = effectiveTime();
    Nanoseconds next = command.offset;
    if (from > next) {
        const Nanoseconds steps = (from - command.offset + command.period - 1) / command.period;
        next = command.offset + steps * command.period;
    }
    out.event = event->id;
    out.nextTime = next;
    out.taskName = task->name;
    return Result::success();
}

}  // namespace leme
