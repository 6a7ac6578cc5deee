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

void Model::removeIncomingLinkTo(const Field* destination) {
    std::erase_if(incoming_, [&](const FieldLink& l) { return l.destination == destination; });
}

void Model::forcingChanged(Field& field) {
    if (field.meta().kind == FieldKind::Output) return;
    std::erase(forcedInputs_, &field);
    if (field.anyForced()) forcedInputs_.push_back(&field);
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
