// FrameRotation: v_B = q^-1 v_J q for the attitude q of the body frame relative to J2000
// (q turns body axes into J2000; identity = body axes along J2000).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "models/environment/astro_constants.h"
#include "models/environment/frame_rotation.h"
#include "tests/models/environment/environment_bench.h"

namespace leme::models {

namespace {
struct RotationBench {
    testing::EnvironmentBench bench;
    testing::Source& source = bench.add<testing::Source>("Source");
    RotationBench() {
        bench.add<FrameRotation>("Sun_J2BF");
        bench.start({{"Source.Y_Vector", "Sun_J2BF.FrameRot_U_Vector_J"},
                     {"Source.Y_Attitude_J", "Sun_J2BF.FrameRot_U_Attitude_J"}});
    }
    Eigen::Vector3d rotated() { return bench.vector("Sun_J2BF.FrameRot_Y_Vector_B"); }
};
}  // namespace

TEST(FrameRotation, IdentityAttitudeLeavesTheVector) {
    RotationBench b;
    b.source.vector = {1.0, -2.0, 3.0};
    ASSERT_TRUE(b.bench.run(0.0));
    EXPECT_TRUE(b.rotated().isApprox(Eigen::Vector3d(1.0, -2.0, 3.0), 1e-15));
}

// Body turned +90 deg about J2000 Z: body X is along J2000 Y, body Y along J2000 -X. So J2000
// +Y reads (1, 0, 0) in the body, J2000 +X reads (0, -1, 0); Z is unchanged.
TEST(FrameRotation, NinetyDegreesAboutZ) {
    RotationBench b;
    b.source.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
    b.source.vector = {0.0, 1.0, 0.0};
    ASSERT_TRUE(b.bench.run(0.0));
    EXPECT_TRUE(b.rotated().isApprox(Eigen::Vector3d(1.0, 0.0, 0.0), 1e-15));
    b.source.vector = {1.0, 0.0, 0.5};
    ASSERT_TRUE(b.bench.run(0.1));
    EXPECT_LT((b.rotated() - Eigen::Vector3d(0.0, -1.0, 0.5)).norm(), 1e-15);
}

// A quaternion that is not quite unit (as a user might set it) is normalised, not applied as a
// scaling; the stored quaternion is x, y, z, w.
TEST(FrameRotation, SetQuaternionIsNormalised) {
    RotationBench b;
    b.bench.sim.removeLinkTo("Sun_J2BF.FrameRot_U_Attitude_J");
    // 90 degrees about Z, at norm 0.71.
    ASSERT_TRUE(
        b.bench.execute(SteeringAction::Set, "Sun_J2BF.FrameRot_U_Attitude_J", "[0, 0, 0.5, 0.5]"));
    b.source.vector = {0.0, 2.0, 0.0};
    ASSERT_TRUE(b.bench.run(0.0));
    EXPECT_LT((b.rotated() - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), 1e-15);
}

// Albedo_J2BF's use (thesis 6.1.1): a user vector injected in J2000 is added before rotating.
TEST(FrameRotation, InjectedVectorIsAddedInJ2000) {
    RotationBench b;
    b.source.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
    b.source.vector = {0.0, 1.0, 0.0};
    ASSERT_TRUE(
        b.bench.execute(SteeringAction::Force, "Sun_J2BF.FrameRot_P_Injection_J", "[0, 0, 3]"));
    ASSERT_TRUE(b.bench.run(0.0));
    EXPECT_LT((b.rotated() - Eigen::Vector3d(1.0, 0.0, 3.0)).norm(), 1e-15);
}

}  // namespace leme::models
