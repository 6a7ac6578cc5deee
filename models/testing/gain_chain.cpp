#include "models/testing/gain_chain.h"

#include <stdexcept>

#include "models/testing/gain.h"

namespace leme::models {

namespace {}  // namespace

GainChain::GainChain(std::string name) : Model(std::move(name)) {
    first_ = static_cast<Gain*>(&addChild(std::make_unique<Gain>("G1")));
    second_ = static_cast<Gain*>(&addChild(std::make_unique<Gain>("G2")));
}

void GainChain::publish(Publisher& p) {
    p.field("Chain_U_Input", input_, {.description = "input of G1", .kind = FieldKind::Input});
    p.field("Chain_Y_Output", output_, {.description = "output of G2", .kind = FieldKind::Output});
    // The internal links (FieldLink carries forced values, as kernel links do).
    p.dependsOn("G1.Gain_U_Input", {"Chain_U_Input"});
    p.dependsOn("G2.Gain_U_Input", {"G1.Gain_Y_Output"});
    p.dependsOn("Chain_Y_Output", {"G2.Gain_Y_Output"});
    p.entryPoint(
        "Step", [this] { step(); }, "run G1 then G2");
}

void GainChain::connect() {
    intoFirst_ = {&field("Chain_U_Input"), &first_->field("Gain_U_Input")};
    firstToSecond_ = {&first_->field("Gain_Y_Output"), &second_->field("Gain_U_Input")};
    fromSecond_ = {&second_->field("Gain_Y_Output"), &field("Chain_Y_Output")};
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
