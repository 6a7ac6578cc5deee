// The thesis's live steering acts on the baseline (issue 13): rewiring two CSS signals as an
// assembly inversion found in AIT would (thesis 6.9), and moving the orbit to a slower task
// (thesis 6.12), with what each must show: the Sun determination the geometry predicts, a
// state that survives snapshot/restore and replays to the same bytes, and an orbit that stays
// within 1 m at 6000 s.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>

#include "kernel/literal.h"
#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "kernel/simulator.h"
#include "models/register_models.h"

namespace leme {
namespace {

const ModelRegistry& registry() {
    static const ModelRegistry instance = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    return instance;
}

std::unique_ptr<Simulator> loadBaseline() {
    LoadedScenario loaded = loadScenario(LEME_SOURCE_DIR "/scenarios/baseline", registry());
    EXPECT_TRUE(loaded.errors.empty()) << (loaded.errors.empty() ? "" : loaded.errors.front());
    return std::move(loaded.simulator);
}

Nanoseconds at(double seconds) { return secondsToNanoseconds(seconds); }

// Every field as readers see it, in one string of bytes.
std::string everyField(const Simulator& sim) {
    std::string bytes;
    for (const Field* f : sim.fields()) {
        bytes.append(reinterpret_cast<const char*>(f->effectiveData()), f->byteSize());
    }
    return bytes;
}

double element(const Simulator& sim, const std::string& path, std::size_t i = 0) {
    const Field* f = sim.findField(path);
    EXPECT_NE(f, nullptr) << path;
    return f ? f->elementAsDouble(i) : std::nan("");
}

Eigen::Vector3d vector(const Simulator& sim, const std::string& path) {
    return {element(sim, path, 0), element(sim, path, 1), element(sim, path, 2)};
}

SteeringCommand link(const std::string& from, const std::string& to) {
    SteeringCommand c{SteeringAction::Link, to, {}};
    c.source = from;
    return c;
}

// The least-squares Sun of the flight software (models/obc/flight/sun_determination.c) from
// the sensor normals and currents alone: n_i . s = I_i / Imax over the lit sensors.
Eigen::Vector3d leastSquaresSun(const Simulator& sim, const std::array<double, 8>& currents) {
    const double maxCurrent = element(sim, "SunDet.SunDet_P_MaxCurrent");
    const double threshold = element(sim, "SunDet.SunDet_P_CurrentThreshold");
    const double minRatio = std::sin(element(sim, "SunDet.SunDet_P_MinElevation"));
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    int lit = 0;
    for (std::size_t i = 0; i < 8; ++i) {
        const double ratio = currents[i] / maxCurrent;
        if (!(currents[i] > threshold) || ratio < minRatio) continue;
        Eigen::Vector3d n(element(sim, "SunDet.SunDet_P_Boresights_B", 3 * i),
                          element(sim, "SunDet.SunDet_P_Boresights_B", 3 * i + 1),
                          element(sim, "SunDet.SunDet_P_Boresights_B", 3 * i + 2));
        n.normalize();
        a += n * n.transpose();
        b += ratio * n;
        ++lit;
    }
    EXPECT_GE(lit, 3) << "the check needs three lit sensors";
    return a.ldlt().solve(b).normalized();
}

TEST(BaselineSteering, SwappingTwoCssSignalsMovesTheSunAsTheGeometryPredicts) {
    auto live = loadBaseline();
    ASSERT_TRUE(live);
    ASSERT_TRUE(live->run(at(600)));
    // SunDet takes CSS1 where CSS2 belongs and the other way round: eight element links.
    ASSERT_TRUE(live->execute({SteeringAction::Unlink, "SunDet.SunDet_U_Currents", {}}));
    for (int i = 0; i < 8; ++i) {
        const int from = i == 0 ? 1 : i == 1 ? 0 : i;
        ASSERT_TRUE(live->execute(link("CSSAsbShadow.CSS_Y_Currents[" + std::to_string(from) + "]",
                                       "SunDet.SunDet_U_Currents[" + std::to_string(i) + "]")));
    }
    StateWriter snapshot;
    live->storeState(snapshot);
    ASSERT_TRUE(live->run(at(610)));

    std::array<double, 8> css{};
    std::array<double, 8> seen{};
    for (std::size_t i = 0; i < 8; ++i) {
        css[i] = element(*live, "CSSAsbShadow.CSS_Y_Currents", i);
        seen[i] = element(*live, "SunDet.SunDet_U_Currents", i);
    }
    EXPECT_EQ(seen[0], css[1]);
    EXPECT_EQ(seen[1], css[0]);
    for (std::size_t i = 2; i < 8; ++i) EXPECT_EQ(seen[i], css[i]);
    ASSERT_NE(css[0], css[1]) << "choose a time when CSS1 and CSS2 read differently";

    const Eigen::Vector3d determined = vector(*live, "SunDet.SunDet_Y_SunVector_B");
    EXPECT_LT((determined - leastSquaresSun(*live, seen)).norm(), 1e-9);
    // The swap is an error the geometry makes visible: the unswapped currents point elsewhere.
    EXPECT_GT((determined - leastSquaresSun(*live, css)).norm(), 1e-3);

    // Restored into a fresh load, the rewiring is there and the run is the same, byte for byte.
    auto restored = loadBaseline();
    ASSERT_TRUE(restored->restoreState(snapshot.bytes().data(), snapshot.bytes().size()));
    ASSERT_TRUE(restored->run(at(610)));
    EXPECT_EQ(everyField(*restored), everyField(*live));
    // And the journal replayed from the start gives the same bytes.
    auto replayed = loadBaseline();
    replayed->scheduleJournal(live->journal());
    ASSERT_TRUE(replayed->run(at(610)));
    EXPECT_EQ(everyField(*replayed), everyField(*live));
}

TEST(BaselineSteering, TheOrbitMovedToATenSecondTaskStaysWithinOneMetre) {
    auto reference = loadBaseline();
    auto slow = loadBaseline();
    ASSERT_TRUE(reference && slow);
    // The PD controller samples the attitude at 10 Hz: with the plant updated every 10 s the
    // closed loop is unstable (a sampled-loop fact, not a model error), so both runs fly with the
    // control torque cut, as the thesis's scenario 6.12 flies its orbit without attitude control.
    for (Simulator* sim : {reference.get(), slow.get()}) {
        ASSERT_TRUE(sim->execute({SteeringAction::Force, "SCDynamics.SCDyn_U_Torque_B",
                                  *parseLiteral("[0,0,0]")}));
    }
    SteeringCommand reschedule{SteeringAction::Reschedule, "SCDynamics", {}};
    reschedule.period = at(10);
    ASSERT_TRUE(slow->execute(reschedule));
    ASSERT_EQ(slow->journal().size(), 2u);
    EXPECT_EQ(slow->journal()[1].command.target, "Dynamics");  // the model's own task
    ASSERT_TRUE(reference->run(at(6000)));
    ASSERT_TRUE(slow->run(at(6000)));
    const Eigen::Vector3d r0 = vector(*reference, "SCDynamics.SCDyn_Y_Position_J");
    const Eigen::Vector3d r1 = vector(*slow, "SCDynamics.SCDyn_Y_Position_J");
    EXPECT_LT((r1 - r0).norm(), 1.0) << "orbit at 6000 s moved by " << (r1 - r0).norm() << " m";
    EXPECT_GT(r0.norm(), 7.0e6);
    // The task really ran 601 times (0, 10, ... 6000), not 60001.
    EXPECT_EQ(slow->findEntryPoint("SCDynamics.Step")->runs, 601u);
}

// A viewer reads the albedo grid through the kernel's inspection interface (no model class):
// the baseline's 1 deg x 5 deg grid is 180 x 72 cells, and from 700 km the spacecraft sees the
// cap within arccos(R / (R + h)) = 26.6 deg of its nadir: about 5.3 % of the sphere's cells.
TEST(BaselineSteering, TheAlbedoGridIsInspectedByTopic) {
    auto sim = loadBaseline();
    ASSERT_TRUE(sim->run(at(1)));
    InspectionTable table;
    EXPECT_FALSE(sim->inspect("no-such-topic", table));
    ASSERT_TRUE(sim->inspect("albedo-grid", table));
    EXPECT_EQ(table.rows, 180u);
    EXPECT_EQ(table.columns, 72u);
    const auto* visibility = table.quantity("visibility");
    const auto* reflectivity = table.quantity("reflectivity");
    ASSERT_TRUE(visibility && reflectivity);
    ASSERT_EQ(visibility->size(), 12960u);
    double seenArea = 0.0;
    double area = 0.0;
    for (std::size_t cell = 0; cell < visibility->size(); ++cell) {
        // Equal-angle cells: a cell's area goes as the cosine of its latitude.
        const double latitude = (double(cell / 72) + 0.5) * M_PI / 180.0 - M_PI / 2.0;
        area += std::cos(latitude);
        if ((static_cast<unsigned>((*visibility)[cell]) & 1u) != 0) seenArea += std::cos(latitude);
        EXPECT_GE((*reflectivity)[cell], 0.0);
        EXPECT_LE((*reflectivity)[cell], 1.0);
    }
    const double cap = (1.0 - 6378137.0 / 7078137.0) / 2.0;  // the cap's share of the sphere
    EXPECT_NEAR(seenArea / area, cap, 0.004);
}

}  // namespace
}  // namespace leme
