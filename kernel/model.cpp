#include "kernel/model.h"

#include <algorithm>
#include <stdexcept>

#include "kernel/field_link.h"

namespace leme {

Model::Model(std::string name) : name_(std::move(name)) {}

Model::~Model() = default;

std::string Model::path() const { return parent_ ? parent_->path() + "/" + name_ : name_; }

void Model::attach(const Services* services, std::string typeName) {
    services_ = services;
    if (!typeName.empty()) typeName_ = std::move(typeName);
}

Model& Model::addChild(std::unique_ptr<Model> child) {
    child->parent_ = this;
    children_.push_back(std::move(child));
    return *children_.back();
}

void Model::prepareInputs() {
    for (const FieldLink& link : incoming_) link.transfer();
    for (Field* field : forcedInputs_) field->overwriteWithForced();
}

void Model::addIncomingLink(const FieldLink& link) { incoming_.push_back(link); }

void Model::removeIncomingLinks(const Field* destination, std::optional<std::size_t> element) {
    std::erase_if(incoming_, [&](const FieldLink& l) {
        return l.destination == destination && (!element || l.writes(*element));
    });
}

void Model::forcingChanged(Field& field) {
    if (field.meta().kind == FieldKind::Output) {
        forcedOutputs_ = 0;
        for (const auto& f : fields_) {
            if (f->meta().kind == FieldKind::Output && f->anyForced()) ++forcedOutputs_;
        }
        return;
    }
    std::erase(forcedInputs_, &field);
    if (field.anyForced()) forcedInputs_.push_back(&field);
}

const Field* Model::fieldAt(const void* member) const {
    for (const auto& f : fields_) {
        if (f->data() == member) return f.get();
    }
    return nullptr;
}

Field* Model::findRelativeField(const std::string& name) const {
    const auto dot = name.find('.');
    if (dot == std::string::npos) {
        for (const auto& f : fields_) {
            if (f->name() == name) return f.get();
        }
        return nullptr;
    }
    const std::string childName = name.substr(0, dot);
    for (const auto& child : children_) {
        if (child->name() == childName) return child->findRelativeField(name.substr(dot + 1));
    }
    return nullptr;
}

Logger& Model::logger() const {
    if (!services_) throw std::logic_error(path() + ": services used before Connect");
    return services_->logger;
}

const TimeKeeper& Model::time() const {
    if (!services_) throw std::logic_error(path() + ": services used before Connect");
    return services_->time;
}

EventManager& Model::events() const {
    if (!services_) throw std::logic_error(path() + ": services used before Connect");
    return services_->events;
}

Field& Model::field(const std::string& name) const {
    for (const auto& f : fields_) {
        if (f->name() == name) return *f;
    }
    throw std::logic_error(path() + ": missing field " + name);
}

}  // namespace leme
