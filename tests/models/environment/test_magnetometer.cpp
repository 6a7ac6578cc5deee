// MGM: bias plus seeded Gaussian noise, reproducible per seed and through snapshots.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "models/environment/magnetometer.h"
#include "tests/models/environment/environment_bench.h"

namespace leme::models {

namespace {
struct MgmBench {
    testing::EnvironmentBench bench;
    Magnetometer& mgm = bench.add<Magnetometer>("MGM");
    MgmBench(const std::string& seed, const std::string& noise = "1e-7") {
        bench.start({});
        // Parameters set after initialise take effect before the next instant.
        EXPECT_TRUE(bench.execute(SteeringAction::Set, "MGM.MGM_U_Field_B", "[2e-5, -1e-5, 3e-5]"));
        EXPECT_TRUE(bench.execute(SteeringAction::Set, "MGM.MGM_P_Bias_B", "[1e-6, 0, -1e-6]"));
        EXPECT_TRUE(bench.execute(SteeringAction::Set, "MGM.MGM_P_NoiseStd", noise));
        EXPECT_TRUE(bench.execute(SteeringAction::Set, "MGM.MGM_P_Seed", seed));
    }
    std::vector<Eigen::Vector3d> measure(int steps) {
        std::vector<Eigen::Vector3d> out;
        for (int i = 0; i < steps; ++i) {
            EXPECT_TRUE(bench.run(nanosecondsToSeconds(bench.sim.simulationTime()) +
                                  (out.empty() && bench.sim.instantsExecuted() == 0 ? 0.0 : 0.1)));
            out.push_back(bench.vector("MGM.MGM_Y_Field_B"));
        }
        return out;
    }
};
}  // namespace

// Without noise the measurement is the field plus the bias.
TEST(MGM, MeasuresFieldPlusBias) {
    MgmBench b("1", "0");
    const auto m = b.measure(1);
    EXPECT_LT((m[0] - Eigen::Vector3d(2.1e-5, -1e-5, 2.9e-5)).norm(), 1e-18);
    EXPECT_EQ(b.bench.value("MGM.MGM_Y_Valid"), 1.0);
}

// Same seed, same sequence; another seed, another sequence.
TEST(MGM, NoiseIsReproduciblePerSeed) {
    MgmBench a("42"), same("42"), other("43");
    const auto ma = a.measure(20), msame = same.measure(20), mother = other.measure(20);
    for (int i = 0; i < 20; ++i) {
        EXPECT_EQ(ma[i], msame[i]) << i;
        EXPECT_NE(ma[i], mother[i]) << i;
    }
}

// Sample mean and standard deviation of 30000 draws (10000 steps x 3 axes): the mean within
// 4 sigma/sqrt(N) of field + bias, the deviation within 3 % of the parameter.
TEST(MGM, NoiseHasTheRequestedStatistics) {
    MgmBench b("7");
    const auto m = b.measure(10000);
    const Eigen::Vector3d truth{2.1e-5, -1e-5, 2.9e-5};
    double sum = 0, sumSquares = 0;
    for (const auto& v : m) {
        for (int axis = 0; axis < 3; ++axis) {
            const double e = v[axis] - truth[axis];
            sum += e;
            sumSquares += e * e;
        }
    }
    const double n = 3.0 * static_cast<double>(m.size());
    EXPECT_LT(std::abs(sum / n), 4 * 1e-7 / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sumSquares / n), 1e-7, 0.03e-7);
}

// store()/restore() keep the generator: after a restore the same draws come again.
TEST(MGM, SnapshotRestoresTheNoiseSequence) {
    MgmBench b("5");
    b.measure(10);
    StateWriter writer;
    b.mgm.store(writer);
    const auto first = b.measure(5);
    StateReader reader(writer.bytes().data(), writer.bytes().size());
    b.mgm.restore(reader);
    EXPECT_TRUE(reader.atEnd());
    const auto again = b.measure(5);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(first[i], again[i]) << i;
}

// The health flag is true until a user forces it false (sensor failure injection).
TEST(MGM, HealthFlagCanBeForcedFalse) {
    MgmBench b("1");
    b.measure(1);
    EXPECT_EQ(b.bench.value("MGM.MGM_Y_Valid"), 1.0);
    ASSERT_TRUE(b.bench.execute(SteeringAction::Force, "MGM.MGM_Y_Valid", "false"));
    b.measure(1);
    EXPECT_EQ(b.bench.value("MGM.MGM_Y_Valid"), 0.0);
}

}  // namespace leme::models
