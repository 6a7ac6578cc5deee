#include "models/testing/gain.h"

namespace leme::models {

void Gain::publish(Publisher& p) {
    p.field("Gain_U_Input", input_, {.description = "input u", .kind = FieldKind::Input});
    p.field("Gain_P_Gain", gain_, {.description = "gain", .kind = FieldKind::Parameter});
    p.field("Gain_P_Bias", bias_, {.description = "bias", .kind = FieldKind::Parameter});
    p.field("Gain_Y_Output", output_,
            {.description = "gain * input + bias", .kind = FieldKind::Output});
    p.dependsOn("Gain_Y_Output", {"Gain_U_Input", "Gain_P_Gain", "Gain_P_Bias"});
    p.entryPoint("Step", [this] { step(); }, "compute the output");
}

}  // namespace leme::models
