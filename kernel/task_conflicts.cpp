#include "kernel/task_conflicts.h"

#include <algorithm>

#include "kernel/field_link.h"
#include "kernel/model.h"

namespace leme {

namespace {

// "Inst/Child.Field" -> "Inst": the top model of a field's path.
std::string rootOfPath(const std::string& path) { return path.substr(0, path.find_first_of("/.")); }

const Model* rootOf(const Model* model) {
    while (model && model->parent()) model = model->parent();
    return model;
}

// Every link into the tree of `model` from outside it: the models the tree reads.
void linkSources(const Model& model, const std::string& rootName, std::vector<std::string>& out) {
    for (const FieldLink& link : model.incomingLinks()) {
        const std::string source = rootOfPath(link.source->path());
        if (source != rootName) out.push_back(source);
    }
    for (const auto& child : model.children()) linkSources(*child, rootName, out);
}

bool intersects(const std::vector<int>& a, const std::vector<int>& b) {
    auto i = a.begin();
    auto j = b.begin();
    while (i != a.end() && j != b.end()) {
        if (*i == *j) return true;
        if (*i < *j) {
            ++i;
        } else {
            ++j;
        }
    }
    return false;
}

bool independent(const EntryPoint* a, const EntryPoint* b) {
    return a != b &&
           std::find(a->independentOf.begin(), a->independentOf.end(), b) != a->independentOf.end();
}

void sortUnique(std::vector<int>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

int TaskConflicts::modelNumber(const std::string& rootName) {
    return numbers_.emplace(rootName, static_cast<int>(numbers_.size())).first->second;
}

const TaskConflicts::Footprint& TaskConflicts::footprint(const Task& task) {
    if (auto it = footprints_.find(&task); it != footprints_.end()) return it->second;
    Footprint f;
    std::vector<std::string> sources;
    for (const EntryPoint* ep : task.entryPoints) {
        const Model* root = rootOf(ep->owner);
        // An entry point of no model may touch anything: it conflicts with every task.
        const std::string name = root ? root->name() : std::string("/");
        f.touches.push_back({modelNumber(name), ep});
        f.roots.push_back(f.touches.back().model);
        if (root) linkSources(*root, name, sources);
    }
    for (const std::string& s : sources) f.reads.push_back(modelNumber(s));
    sortUnique(f.roots);
    sortUnique(f.reads);
    return footprints_.emplace(&task, std::move(f)).first->second;
}

bool TaskConflicts::conflict(const Task& earlier, const Task& later) {
    const Footprint& a = footprint(earlier);
    const Footprint& b = footprint(later);
    const int everything = modelNumber("/");
    auto ownerless = [&](const Footprint& f) {
        return std::binary_search(f.roots.begin(), f.roots.end(), everything);
    };
    if (ownerless(a) || ownerless(b)) return true;
    if (intersects(b.reads, a.roots) || intersects(a.reads, b.roots)) return true;
    for (const Touch& x : a.touches) {
        for (const Touch& y : b.touches) {
            if (x.model == y.model && !independent(x.entryPoint, y.entryPoint)) return true;
        }
    }
    return false;
}

void TaskConflicts::waits(const std::vector<Task*>& tasks,
                          std::vector<std::vector<std::uint32_t>>& out) {
    out.resize(tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        out[i].clear();
        for (std::size_t j = 0; j < i; ++j) {
            if (conflict(*tasks[j], *tasks[i])) out[i].push_back(static_cast<std::uint32_t>(j));
        }
    }
}

}  // namespace leme
