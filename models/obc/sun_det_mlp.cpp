#include "models/obc/sun_det_mlp.h"

#include <filesystem>
#include <stdexcept>

#ifndef LEME_RESOURCE_DIR
#error "LEME_RESOURCE_DIR must name the resources directory (models/illumination/sources.cmake)"
#endif

namespace leme::models {

void SunDetMLP::publish(Publisher& p) {
    p.array("SunMLP_U_Currents", currents_,
            {.unit = "mA",
             .description = "CSS1..CSS8 currents (CSSAsbShadow.CSS_Y_Currents)",
             .kind = FieldKind::Input});
    p.field("SunMLP_P_Weights", weightsFile_,
            {.description = "the network's weights, in resources/ unless absolute (read at "
                            "Configure)",
             .kind = FieldKind::Parameter,
             .refusal = [this] {
                 return weights_.w1.size() > 0
                            ? std::string("the weights are read when the scenario is built")
                            : std::string();
             }});
    p.field("SunMLP_P_MaxCurrent", maxCurrent_,
            {.unit = "mA",
             .description = "the currents are divided by it before the network",
             .kind = FieldKind::Parameter,
             .min = 1e-6});
    p.field("SunMLP_P_CurrentThreshold", currentThreshold_,
            {.unit = "mA",
             .description = "with no current above it (eclipse) the vector is held, invalid",
             .kind = FieldKind::Parameter,
             .min = 0.0});
    p.field("SunMLP_Y_SunVector_B", sunVector_,
            {.description = "unit vector to the Sun, body frame; the last one while invalid",
             .kind = FieldKind::Output,
             .state = true});
    p.field(
        "SunMLP_Y_Valid", valid_,
        {.description = "a sensor is lit: the vector is this cycle's", .kind = FieldKind::Output});
    const std::vector<std::string> sources = {"SunMLP_U_Currents", "SunMLP_P_MaxCurrent",
                                              "SunMLP_P_CurrentThreshold"};
    p.dependsOn("SunMLP_Y_SunVector_B", sources);
    p.dependsOn("SunMLP_Y_Valid", sources);
    p.entryPoint(
        "Step", [this] { step(); }, "determine the Sun vector from the CSS currents");
}

void SunDetMLP::configure() {
    std::filesystem::path file(weightsFile_.str());
    if (file.is_relative()) file = std::filesystem::path(LEME_RESOURCE_DIR) / file;
    weights_ = readMlpWeights(file.string());
    if (weights_.w1.cols() != static_cast<long>(kSensorCount) || weights_.w2.rows() != 3) {
        throw std::runtime_error(file.string() +
                                 ": the network must take 8 currents and give 3 "
                                 "components");
    }
}

void SunDetMLP::step() {
    Eigen::VectorXd x(static_cast<long>(kSensorCount));
    bool lit = false;
    for (std::size_t i = 0; i < kSensorCount; ++i) {
        x(static_cast<long>(i)) = currents_[i] / maxCurrent_;
        lit = lit || currents_[i] > currentThreshold_;
    }
    valid_ = false;
    if (!lit) return;
    const Eigen::Vector3d sun = weights_.evaluate(x).head<3>();
    if (!(sun.norm() > 0.0)) return;
    sunVector_ = sun.normalized();
    valid_ = true;
}

}  // namespace leme::models
