// Gyro, STR and GPS: seeded noise that is reproducible with the same seed and differs with
// another, bias and noise statistics, and the health flag a user forces false.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "models/dynamics/gps.h"
#include "models/dynamics/gyro.h"
#include "models/dynamics/star_tracker.h"
#include "tests/models/dynamics/dynamics_rig.h"

namespace leme {

namespace {

// A rig with the three sensors fed with constant truth; returns their outputs at each instant.
struct SensorRig : testing::DynamicsRig {
    explicit SensorRig(std::int64_t seed) {
        add<models::Gyro>("Gyro");
        add<models::StarTracker>("STR");
        add<models::Gps>("GPS");
        set("Gyro.Gyro_P_Seed", std::to_string(seed));
        set("STR.STR_P_Seed", std::to_string(seed));
        set("GPS.GPS_P_Seed", std::to_string(seed));
        set("Gyro.Gyro_U_Rate_B", "[0.01,0.02,-0.03]");
        set("Gyro.Gyro_P_Bias_B", "[1e-4,-2e-4,3e-4]");
        set("Gyro.Gyro_P_NoiseStdDev", "1e-3");
        set("STR.STR_U_Attitude_J", "[0.5,0.5,0.5,0.5]");
        set("STR.STR_P_NoiseStdDev", "1e-3");
        set("GPS.GPS_U_Position_J", "[7000000,0,0]");
        set("GPS.GPS_U_Velocity_J", "[0,7500,0]");
        set("GPS.GPS_P_PositionNoiseStdDev", "10");
        start({"Gyro.Step", "STR.Step", "GPS.Step"}, 100'000'000);
    }
    std::vector<double> sample(int instants) {
        std::vector<double> out;
        for (int i = 0; i < instants; ++i) {
            EXPECT_TRUE(sim.step());
            for (const char* f :
                 {"Gyro.Gyro_Y_Rate_B", "GPS.GPS_Y_Position_J", "GPS.GPS_Y_Velocity_J"})
                for (std::size_t k = 0; k < 3; ++k) out.push_back(value(f, k));
            for (std::size_t k = 0; k < 4; ++k) out.push_back(value("STR.STR_Y_Attitude_J", k));
        }
        return out;
    }
};

}  // namespace

// Reproducibility is what makes a recorded run replayable (design.md, "Time" and journal):
// the same seed gives the same numbers bit for bit, another seed other numbers.
TEST(Sensors, NoiseIsReproducibleWithTheSameSeedAndDiffersWithAnother) {
    SensorRig a(42), b(42), c(43);
    const std::vector<double> sa = a.sample(50);
    EXPECT_EQ(sa, b.sample(50));
    const std::vector<double> sc = c.sample(50);
    ASSERT_EQ(sa.size(), sc.size());
    for (std::size_t i = 0; i < sa.size(); i += 13) EXPECT_NE(sa[i], sc[i]) << i;
}

// Sample statistics of white Gaussian noise: over N = 4000 samples the mean is within
// 4 sigma/sqrt(N) of the bias and the standard deviation within 5 % of sigma (the standard error
// of a sample standard deviation is sigma/sqrt(2N) = 1.1 %).
TEST(Sensors, GyroNoiseHasTheBiasAsMeanAndTheGivenStandardDeviation) {
    SensorRig rig(7);
    const int n = 4000;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sumSq = Eigen::Vector3d::Zero();
    double strAngleSq = 0.0;
    const Eigen::Quaterniond truth(0.5, 0.5, 0.5, 0.5);
    for (int i = 0; i < n; ++i) {
        ASSERT_TRUE(rig.sim.step());
        const Eigen::Vector3d error =
            rig.vector("Gyro.Gyro_Y_Rate_B") - Eigen::Vector3d(0.01, 0.02, -0.03);
        sum += error;
        sumSq += error.cwiseProduct(error);
        const double angle = truth.angularDistance(rig.quaternion("STR.STR_Y_Attitude_J"));
        strAngleSq += angle * angle;
    }
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Vector3d bias(1e-4, -2e-4, 3e-4);
    for (Eigen::Index k = 0; k < 3; ++k) {
        EXPECT_NEAR(mean[k], bias[k], 4 * 1e-3 / std::sqrt(n)) << k;
        const double sd = std::sqrt(sumSq[k] / n - mean[k] * mean[k]);
        EXPECT_NEAR(sd, 1e-3, 0.05e-3) << k;
    }
    // STR: a rotation by a Gaussian vector with sigma per axis; its angle has RMS sigma sqrt(3).
    EXPECT_NEAR(std::sqrt(strAngleSq / n), 1e-3 * std::sqrt(3.0), 0.05e-3 * std::sqrt(3.0));
}

// Failure injection (thesis 6.1.2: sensors are where the user injects noise and failures):
// the flags are true by default and a forced false is what readers and links see.
TEST(Sensors, HealthFlagsAreTrueAndCanBeForcedFalse) {
    SensorRig rig(1);
    ASSERT_TRUE(rig.sim.step());
    for (const char* flag : {"Gyro.Gyro_Y_Valid", "STR.STR_Y_Valid", "GPS.GPS_Y_Valid"}) {
        EXPECT_EQ(rig.value(flag), 1.0) << flag;
        ASSERT_TRUE(rig.sim.execute({SteeringAction::Force, flag, testing::lit("false")}));
    }
    ASSERT_TRUE(rig.sim.step());
    for (const char* flag : {"Gyro.Gyro_Y_Valid", "STR.STR_Y_Valid", "GPS.GPS_Y_Valid"})
        EXPECT_EQ(rig.value(flag), 0.0) << flag;
}

}  // namespace leme
