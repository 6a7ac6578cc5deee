// The kernel's test models against their closed-form solutions, run through the baseline
// scenario so the whole chain (loader, links, scheduler, time) is exercised.

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace leme {

namespace {

std::unique_ptr<Simulator> loadBaseline() {
    static ModelRegistry registry = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    LoadedScenario loaded = loadScenario(LEME_SOURCE_DIR "/scenarios/testing", registry);
    EXPECT_TRUE(loaded.errors.empty()) << loaded.errors.front();
    return std::move(loaded.simulator);
}

double value(const Simulator& sim, const std::string& path, std::size_t element = 0) {
    return sim.findField(path)->elementAsDouble(element);
}

}  // namespace

// x'' = -(k/m) x with x(0) = 1, v(0) = 0: x = cos(w t), v = -w sin(w t), w = sqrt(k/m) = 2.
TEST(HarmonicOscillator, FollowsTheAnalyticSolutionAndConservesEnergy) {
    auto sim = loadBaseline();
    const double w = 2.0;
    for (double t : {0.0, 1.0, 10.0, 1000.0}) {
        ASSERT_TRUE(sim->run(static_cast<Nanoseconds>(std::llround(t * 1e9))));
        EXPECT_NEAR(value(*sim, "Spring.Osc_Y_Position"), std::cos(w * t), 1e-9) << t;
        EXPECT_NEAR(value(*sim, "Spring.Osc_Y_Velocity"), -w * std::sin(w * t), 1e-9) << t;
        // E = k x0^2 / 2 = 2 J, conserved.
        EXPECT_NEAR(value(*sim, "Spring.Osc_Y_Energy"), 2.0, 1e-9) << t;
    }
}

// With a constant force F the motion is about the shifted equilibrium F/k.
TEST(HarmonicOscillator, ConstantForceShiftsTheEquilibrium) {
    auto sim = loadBaseline();
    ASSERT_TRUE(sim->execute({SteeringAction::Force, "Spring.Osc_U_Force", *parseLiteral("2")}));
    ASSERT_TRUE(sim->run(5'000'000'000));
    const double equilibrium = 2.0 / 4.0;
    EXPECT_NEAR(value(*sim, "Spring.Osc_Y_Position"),
                equilibrium + (1.0 - equilibrium) * std::cos(2.0 * 5.0), 1e-9);
}

// A constant rate w about body Z turns the body X axis by w t: q = (0, 0, sin(wt/2), cos(wt/2)).
TEST(Spinner, MatchesTheClosedFormRotation) {
    auto sim = loadBaseline();
    ASSERT_TRUE(sim->run(12'300'000'000));
    const double angle = 0.1 * 12.3;
    EXPECT_NEAR(value(*sim, "Body.Spin_Y_Attitude", 2), std::sin(angle / 2), 1e-12);
    EXPECT_NEAR(value(*sim, "Body.Spin_Y_Attitude", 3), std::cos(angle / 2), 1e-12);
    EXPECT_NEAR(value(*sim, "Body.Spin_Y_BodyX_J", 0), std::cos(angle), 1e-12);
    EXPECT_NEAR(value(*sim, "Body.Spin_Y_BodyX_J", 1), std::sin(angle), 1e-12);
}

// Setting the attitude state mid-run restarts the rotation from there ("sets q", Table 6.7).
TEST(Spinner, ASetOnTheStateChangesTheState) {
    auto sim = loadBaseline();
    ASSERT_TRUE(sim->run(1'000'000'000));
    // 90 degrees about Z.
    const double h = std::sqrt(0.5);
    ASSERT_TRUE(
        sim->execute({SteeringAction::Set, "Body.Spin_Y_Attitude",
                      *parseLiteral("[0,0," + std::to_string(h) + "," + std::to_string(h) + "]")}));
    ASSERT_TRUE(sim->run(2'000'000'000));
    // The set takes effect before the instant at 1.1 s, which brings the model from its last
    // time (1.0 s) onward: from the set attitude the body turns 0.1 rad/s * 1.0 s by 2.0 s.
    const double angle = M_PI / 2 + 0.1;
    EXPECT_NEAR(value(*sim, "Body.Spin_Y_BodyX_J", 0), std::cos(angle), 1e-6);
    EXPECT_NEAR(value(*sim, "Body.Spin_Y_BodyX_J", 1), std::sin(angle), 1e-6);
}

// The composite's children are addressable and steerable like any model.
TEST(GainChain, ChildrenAreSteerable) {
    auto sim = loadBaseline();
    ASSERT_TRUE(
        sim->execute({SteeringAction::Force, "Chain/G1.Gain_Y_Output", *parseLiteral("10")}));
    ASSERT_TRUE(sim->run(0));
    // G2 = 1 * G1 + (-1), with G1 forced to 10.
    EXPECT_EQ(value(*sim, "Chain.Chain_Y_Output"), 9.0);
}

}  // namespace leme
