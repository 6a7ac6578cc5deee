#include "models/obc/sun_det_select.h"

namespace leme::models {

void SunDetSelect::publish(Publisher& p) {
    p.enumeration("SunSel_P_Algorithm", algorithm_,
                  {.description = "the Sun determination the on-board software uses",
                   .kind = FieldKind::Parameter,
                   .enumNames = {"LeastSquares", "MLP", "Python"}});
    auto candidate = [&](const std::string& name, Eigen::Vector3d& vector, bool& valid,
                         const std::string& what) {
        p.field("SunSel_U_" + name + "_B", vector,
                {.description = what + ": unit vector to the Sun, body frame",
                 .kind = FieldKind::Input});
        p.field("SunSel_U_" + name + "Valid", valid,
                {.description = what + ": the vector is valid", .kind = FieldKind::Input});
    };
    candidate("LeastSquares", leastSquares_, leastSquaresValid_, "least squares (SunDet)");
    candidate("Mlp", mlp_, mlpValid_, "neural network (SunDetMLP)");
    candidate("Python", python_, pythonValid_, "a script (a PythonModel)");
    p.field("SunSel_Y_SunVector_B", sunVector_,
            {.description = "the chosen determination's Sun vector, body frame",
             .kind = FieldKind::Output});
    p.field("SunSel_Y_Valid", valid_,
            {.description = "the chosen determination is valid", .kind = FieldKind::Output});
    const std::vector<std::string> all = {"SunSel_P_Algorithm",         "SunSel_U_LeastSquares_B",
                                          "SunSel_U_LeastSquaresValid", "SunSel_U_Mlp_B",
                                          "SunSel_U_MlpValid",          "SunSel_U_Python_B",
                                          "SunSel_U_PythonValid"};
    p.dependsOn("SunSel_Y_SunVector_B", all);
    p.dependsOn("SunSel_Y_Valid", all);
    p.entryPoint(
        "Step", [this] { step(); }, "pass the chosen determination on");
}

void SunDetSelect::step() {
    switch (algorithm_) {
        case MLP:
            sunVector_ = mlp_;
            valid_ = mlpValid_;
            break;
        case Python:
            sunVector_ = python_;
            valid_ = pythonValid_;
            break;
        default:
            sunVector_ = leastSquares_;
            valid_ = leastSquaresValid_;
            break;
    }
}

}  // namespace leme::models
