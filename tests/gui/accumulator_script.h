#pragma once
// A Python model for the script tests (test_gui_scripts, test_gui_bad_input): an accumulator
// whose total grows by its rate at every step.

namespace leme::gui::testing {

inline const char* const kAccumulatorScript = R"PY(FIELDS = {
    "Acc_U_Rate": {"type": "double", "default": 2.0},
    "Acc_Y_Total": {"type": "double", "state": True},
}

def step(f):
    f.Acc_Y_Total += f.Acc_U_Rate

ENTRY_POINTS = {"Step": step}
)PY";

}  // namespace leme::gui::testing
