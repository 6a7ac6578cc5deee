#include "kernel/publisher.h"

#include <algorithm>
#include <stdexcept>

#include "kernel/model.h"

namespace leme {

void Publisher::add(const std::string& name, FieldType type, std::size_t count, void* data,
                    FieldMeta meta) {
    for (const auto& f : model_.fields_) {
        if (f->name() == name)
            throw std::invalid_argument(model_.path() + ": field " + name + " published twice");
    }
    for (const auto& e : model_.entryPoints_) {
        if (e->name == name)
            throw std::invalid_argument(model_.path() + ": " + name + " is already an entry point");
    }
    model_.fields_.push_back(std::make_unique<Field>(name, model_.path() + "." + name, type, count,
                                                     data, std::move(meta), &model_));
}

void Publisher::field(const std::string& name, bool& value, FieldMeta meta) {
    add(name, FieldType::Bool, 1, &value, std::move(meta));
}
void Publisher::field(const std::string& name, std::int32_t& value, FieldMeta meta) {
    add(name, FieldType::Int32, 1, &value, std::move(meta));
}
void Publisher::field(const std::string& name, std::int64_t& value, FieldMeta meta) {
    add(name, FieldType::Int64, 1, &value, std::move(meta));
}
void Publisher::field(const std::string& name, double& value, FieldMeta meta) {
    add(name, FieldType::Double, 1, &value, std::move(meta));
}
void Publisher::field(const std::string& name, Eigen::Vector3d& value, FieldMeta meta) {
    add(name, FieldType::Vector3, 3, value.data(), std::move(meta));
}
void Publisher::field(const std::string& name, Eigen::Quaterniond& value, FieldMeta meta) {
    add(name, FieldType::Quaternion, 4, value.coeffs().data(), std::move(meta));
}
void Publisher::array(const std::string& name, std::span<double> values, FieldMeta meta) {
    add(name, FieldType::DoubleArray, values.size(), values.data(), std::move(meta));
}
void Publisher::enumeration(const std::string& name, std::int32_t& value, FieldMeta meta) {
    if (meta.enumNames.empty()) {
        throw std::invalid_argument(model_.path() + ": enumeration " + name + " has no names");
    }
    meta.min = 0;
    meta.max = static_cast<double>(meta.enumNames.size() - 1);
    add(name, FieldType::Enum, 1, &value, std::move(meta));
}

void Publisher::field(const std::string& name, FieldString& value, FieldMeta meta) {
    add(name, FieldType::String, 1, &value, std::move(meta));
}

void Publisher::entryPoint(const std::string& name, std::function<void()> body,
                           std::string description) {
    for (const auto& f : model_.fields_) {
        if (f->name() == name)
            throw std::invalid_argument(model_.path() + ": " + name + " is already a field");
    }
    for (const auto& e : model_.entryPoints_) {
        if (e->name == name)
            throw std::invalid_argument(model_.path() + ": entry point " + name +
                                        " published twice");
    }
    auto ep = std::make_unique<EntryPoint>();
    ep->name = name;
    ep->path = model_.path() + "." + name;
    ep->description = std::move(description);
    ep->body = std::move(body);
    ep->owner = &model_;
    model_.entryPoints_.push_back(std::move(ep));
}

void Publisher::entryPoint(const std::string& name, std::function<void()> prepare,
                           std::function<std::size_t()> parts,
                           std::function<void(std::size_t)> part, std::function<void()> finish,
                           std::string description) {
    entryPoint(name, std::move(prepare), std::move(description));
    EntryPoint& ep = *model_.entryPoints_.back();
    ep.parts = std::move(parts);
    ep.part = std::move(part);
    ep.finish = std::move(finish);
}

void Publisher::independent(const std::vector<std::string>& entryPoints) {
    std::vector<EntryPoint*> group;
    for (const std::string& name : entryPoints) {
        auto it = std::find_if(model_.entryPoints_.begin(), model_.entryPoints_.end(),
                               [&](const auto& ep) { return ep->name == name; });
        if (it == model_.entryPoints_.end()) {
            throw std::invalid_argument(model_.path() + ": independent entry point " + name +
                                        " is not published");
        }
        group.push_back(it->get());
    }
    std::shared_ptr<std::mutex> lock;  // one per model: its inputs are one memory
    for (const auto& ep : model_.entryPoints_) {
        if (ep->inputsLock) lock = ep->inputsLock;
    }
    if (!lock) lock = std::make_shared<std::mutex>();
    for (EntryPoint* ep : group) {
        ep->inputsLock = lock;
        for (EntryPoint* other : group) {
            if (other != ep && std::find(ep->independentOf.begin(), ep->independentOf.end(),
                                         other) == ep->independentOf.end()) {
                ep->independentOf.push_back(other);
            }
        }
    }
}

void Publisher::dependsOn(const std::string& output, std::vector<std::string> sources) {
    model_.dependencies_.push_back({output, std::move(sources)});
}

}  // namespace leme
