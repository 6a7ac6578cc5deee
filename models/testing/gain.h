#pragma once
// y = gain * u + bias: the smallest model with an input, to exercise links and forcing.

#include "kernel/model.h"

namespace leme::models {

class Gain : public Model {
public:
    using Model::Model;

    void publish(Publisher& publisher) override;
    void step() { output_ = gain_ * input_ + bias_; }
    double output() const { return output_; }

private:
    double input_ = 0.0;   // Gain_U_Input
    double gain_ = 1.0;    // Gain_P_Gain
    double bias_ = 0.0;    // Gain_P_Bias
    double output_ = 0.0;  // Gain_Y_Output
};

}  // namespace leme::models
