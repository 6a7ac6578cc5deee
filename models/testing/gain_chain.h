#pragma once
// A composite model: two Gain children in series (G1 then G2), each with its own steerable
// fields at "Chain/G1.Gain_P_Gain", and the chain's own input and output.

#include "kernel/field_link.h"
#include "kernel/model.h"

namespace leme::models {

class Gain;

class GainChain : public Model {
public:
    explicit GainChain(std::string name);

    void publish(Publisher& publisher) override;
    void connect() override;
    void step();

private:
    Gain* first_;
    Gain* second_;
    double input_ = 0.0;   // Chain_U_Input
    double output_ = 0.0;  // Chain_Y_Output
    // Internal wiring, as kernel links would do it, so the children's forcings still apply.
    FieldLink intoFirst_;
    FieldLink firstToSecond_;
    FieldLink fromSecond_;
};

}  // namespace leme::models
