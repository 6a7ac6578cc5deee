#include "models/testing/gain_chain.h"

#include <stdexcept>

#include "models/testing/gain.h"

namespace leme::models {

namespace {
Field& fieldOf(const Model& model, const std::string& name) {
    for (const auto& f : model.fields()) {
        if (f->name() == name) return *f;
    }
    throw std::logic_error(model.path() + ": missing field " + name);
}
}  // namespace

GainChain::GainChain(std::string name) : Model(std::move(name)) {
    first_ = static_cast<Gain*>(&addChild(std::make_unique<Gain>("G1")));
    second_ = static_cast<Gain*>(&addChild(std::make_unique<Gain>("G2")));
}

void GainChain::publish(Publisher& p) {
    p.field("Chain_U_Input", input_, {.description = "input of G1", .kind = FieldKind::Input});
    p.field("Chain_Y_Output", output_, {.description = "output of G2", .kind = FieldKind::Output});
    p.entryPoint("Step", [this] { step(); }, "run G1 then G2");
}

void GainChain::connect() {
    intoFirst_ = {&fieldOf(*this, "Chain_U_Input"), &fieldOf(*first_, "Gain_U_Input")};
    firstToSecond_ = {&fieldOf(*first_, "Gain_Y_Output"), &fieldOf(*second_, "Gain_U_Input")};
    fromSecond_ = {&fieldOf(*second_, "Gain_Y_Output"), &fieldOf(*this, "Chain_Y_Output")};
}

void GainChain::step() {
    intoFirst_.transfer();
    first_->prepareInputs();
    first_->step();
    firstToSecond_.transfer();
    second_->prepareInputs();
    second_->step();
    fromSecond_.transfer();
}

}  // namespace leme::models
