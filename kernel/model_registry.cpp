#include "kernel/model_registry.h"

#include <stdexcept>

#include "kernel/model.h"

namespace leme {

void ModelRegistry::add(const std::string& typeName, Factory factory, std::string description) {
    if (!entries_.emplace(typeName, Entry{std::move(factory), std::move(description)}).second) {
        throw std::invalid_argument("model type " + typeName + " registered twice");
    }
}

bool ModelRegistry::contains(const std::string& typeName) const {
    return entries_.count(typeName) != 0;
}

std::unique_ptr<Model> ModelRegistry::create(const std::string& typeName,
                                             const std::string& instanceName) const {
    auto it = entries_.find(typeName);
    if (it == entries_.end()) return nullptr;
    auto model = it->second.factory(instanceName);
    model->attach(nullptr, typeName);
    return model;
}

std::vector<std::string> ModelRegistry::typeNames() const {
    std::vector<std::string> names;
    for (const auto& [name, entry] : entries_) names.push_back(name);
    return names;
}

const std::string& ModelRegistry::description(const std::string& typeName) const {
    return entries_.at(typeName).description;
}

}  // namespace leme
