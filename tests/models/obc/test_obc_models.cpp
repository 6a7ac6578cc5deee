// The on-board models as the kernel sees them: field rules, and the baseline with its on-board
// software acquiring nadir.

#include <gtest/gtest.h>

#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

TEST(ObcModels, FieldRulesRefuseNegativeAndNaNGainsAndLimits) {
    auto sim = loadScenarioFolder("scenarios/fdir");
    ASSERT_TRUE(sim);
    for (const char* path :
         {"Controller.Ctrl_P_Kp", "Controller.Ctrl_P_Kd", "Controller.Ctrl_P_TorqueLimit",
          "SunDet.SunDet_P_MinElevation", "SunDet.SunDet_P_CurrentThreshold"}) {
        EXPECT_FALSE(steer(*sim, SteeringAction::Set, path, "-1")) << path;
        EXPECT_FALSE(steer(*sim, SteeringAction::Set, path, "nan")) << path;
        EXPECT_TRUE(steer(*sim, SteeringAction::Set, path, "0.1")) << path;
    }
}

// Thesis 6.6: the baseline starts inertial and its nominal mode slews to nadir (+Z down).
TEST(ObcModels, NominalModeAcquiresNadir) {
    auto sim = loadScenarioFolder("scenarios/fdir");
    ASSERT_TRUE(sim);
    ASSERT_TRUE(sim->run(seconds(120)));
    EXPECT_LT(degrees(value(*sim, "Controller.Ctrl_Y_PointingError")), 0.5);
    EXPECT_EQ(value(*sim, "AttDet.AttDet_Y_Mode"), 1.0);  // STR
    // the wings follow the Sun: commanded and measured agree
    EXPECT_FALSE(value(*sim, "FDIR.FDIR_Y_SAG1Fault") != 0);
}

}  // namespace leme
