// The network description in a model block (docs/thermal.md): what it builds, and every error at
// file:line:column like the other scenario errors.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/thermal/thermal_network.h"
#include "tests/models/thermal/thermal_rig.h"

namespace leme {

namespace {

using testing::ScratchFolder;
using testing::ThermalRig;

// The one error of a scenario text, with the scratch folder's path taken off.
std::string errorOf(const ScratchFolder& dir, const std::string& text) {
    ThermalRig rig(dir.write("s.leme", text));
    EXPECT_FALSE(rig.ok());
    EXPECT_EQ(rig.errors.size(), 1u) << (rig.errors.size() > 1 ? rig.errors[1] : "");
    std::string e = rig.firstError();
    const std::string prefix = dir.path() + "/";
    if (e.rfind(prefix, 0) == 0) e.erase(0, prefix.size());
    return e;
}

const models::thermal::ThermalNetwork& network(const ThermalRig& rig, const std::string& name) {
    return *dynamic_cast<const models::thermal::ThermalNetwork*>(rig.sim->findModel(name));
}

}  // namespace

TEST(ThermalDescription, TheBarIsTable69) {
    ThermalRig rig(testing::repositoryPath("scenarios/thermal/bar.leme"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    const Field* t = rig.sim->findField("Bar.Thermal_Y_Temperature");
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->count(), 500u);
    EXPECT_EQ(t->meta().unit, "K");
    EXPECT_TRUE(t->meta().state);
    EXPECT_NE(t->meta().description.find("T.1..T.500"), std::string::npos);
    const auto& net = network(rig, "Bar").network();
    // 500 nodes in order (T.k at index k-1) and deep space.
    ASSERT_EQ(net.nodes.size(), 501u);
    EXPECT_EQ(net.nodes[0].name, "T.1");
    EXPECT_EQ(net.nodes[249].name, "T.250");
    EXPECT_TRUE(net.nodes[500].boundary);
    EXPECT_EQ(net.nodes[500].temperature, 3.0);
    // C = ρ·Cp·A·dx and G = k·A/dx for 0.5 × 5 × 10 cm in 500 nodes.
    const double dx = 0.1 / 500.0;
    EXPECT_NEAR(net.nodes[0].capacitance, 8304.0 * 800.0 * 2.5e-4 * dx, 1e-12);
    EXPECT_NEAR(net.conductors[0].value, 15.0 * 2.5e-4 / dx, 1e-9);
    // 499 links, 100 exposed faces, 1 end face.
    EXPECT_EQ(net.conductors.size(), 499u + 100u + 1u);
    ASSERT_EQ(net.loads.size(), 1u);
    EXPECT_EQ(net.loads[0].name, "Heater");
    EXPECT_EQ(net.loads[0].node, 0u);
    EXPECT_EQ(rig.value("Bar.Thermal_P_Emissivity"), 0.3);
    EXPECT_EQ(rig.value("Bar.Thermal_P_Boundary_Space"), 3.0);
    EXPECT_NE(rig.sim->findField("Bar.Thermal_U_Load_Heater"), nullptr);
    EXPECT_EQ(rig.sim->findField("Bar.Thermal_Y_LinearSolver")->elementText(0), "Band");
}

TEST(ThermalDescription, TheTankIsTable610) {
    ThermalRig rig(testing::repositoryPath("scenarios/thermal/tank.leme"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    const double r = 0.1, pi = std::numbers::pi;
    const auto& net = network(rig, "Tank").network();
    ASSERT_EQ(net.diffusionCount(), 1u);
    EXPECT_NEAR(net.nodes[0].capacitance, 8304.0 * 800.0 * 4.0 / 3.0 * pi * r * r * r, 1e-9);
    ASSERT_EQ(net.conductors.size(), 1u);
    EXPECT_NEAR(net.conductors[0].value, 4.0 * pi * r * r, 1e-15);  // 4πr² to deep space
    ASSERT_EQ(net.solar.size(), 1u);
    EXPECT_NEAR(net.solar[0].area, pi * r * r, 1e-15);  // πr² facing the Sun
    EXPECT_EQ(rig.sim->findField("Tank.Thermal_Y_Temperature")->count(), 1u);
    EXPECT_EQ(rig.value("Tank.Thermal_Y_Temperature"), 273.15);
    // Settable as state: one number for a double[1].
    rig.set("Tank.Thermal_Y_Temperature", "300");
    EXPECT_EQ(rig.value("Tank.Thermal_Y_Temperature"), 300.0);
    EXPECT_EQ(rig.value("Tank.Thermal_P_Emissivity"), 0.7);
    EXPECT_EQ(rig.value("Tank.Thermal_P_Absorptivity"), 0.98);
    EXPECT_EQ(rig.value("Tank.Thermal_P_SolarConstant"), 1370.0);
}

TEST(ThermalDescription, WholeScenarioLoads) {
    ThermalRig rig(testing::repositoryPath("scenarios/thermal"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    for (const char* f :
         {"Bar.Thermal_Y_Temperature", "Tank.Thermal_Y_Temperature", "Tank.Thermal_P_Emissivity",
          "Tank.Thermal_P_Absorptivity", "Tank.Thermal_P_SolarConstant",
          "Bar.Thermal_P_SimTimeStep", "Heater.Heater_Y_On"}) {
        EXPECT_NE(rig.sim->findField(f), nullptr) << f;
    }
    EXPECT_EQ(rig.sim->findField("Heater.Heater_Y_On")->type(), FieldType::Bool);
    EXPECT_EQ(rig.sim->findModel("Bar")->typeName(), "ThermalNetwork");
    EXPECT_EQ(rig.sim->findModel("Tank")->typeName(), "ThermalNetwork");
    EXPECT_EQ(rig.sim->findModel("Heater")->typeName(), "HeaterController");
}

TEST(ThermalDescription, NodesConductorsRangesAndLoads) {
    ScratchFolder dir;
    ThermalRig rig(dir.write("s.leme",
                             "model Net : ThermalNetwork\n"
                             "  node A capacitance 10 temperature 300\n"
                             "  node B density 2 cp 3 volume 4 temperature 310\n"
                             "  chain R 3 length 0.3 area 2 conductivity 5 density 1 cp 1 "
                             "temperature 290\n"
                             "  boundary Sky 4\n"
                             "  conductor A B 0.5\n"
                             "  conductor B R.1 conductivity 2 area 3 length 4\n"
                             "  radiation R.1..R.3 Sky area 0.25 view 0.5 emissivity 0.9\n"
                             "  radiation A Sky area 1\n"
                             "  solar A area 2 absorptivity 0.5\n"
                             "  load Pump B 7\n"
                             "  load Spare A\n"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    const auto& net = network(rig, "Net").network();
    EXPECT_EQ(net.diffusionCount(), 5u);
    EXPECT_EQ(net.nodes[1].capacitance, 24.0);
    EXPECT_NEAR(net.nodes[2].capacitance, 0.2, 1e-15);  // ρ·cp·A·L/N
    EXPECT_EQ(rig.sim->findField("Net.Thermal_Y_Temperature")->count(), 5u);
    EXPECT_EQ(rig.value("Net.Thermal_Y_Temperature", 1), 310.0);
    EXPECT_EQ(rig.value("Net.Thermal_P_Boundary_Sky"), 4.0);
    EXPECT_EQ(rig.value("Net.Thermal_U_Load_Pump"), 7.0);
    EXPECT_EQ(rig.value("Net.Thermal_U_Load_Spare"), 0.0);
    // 2 chain links + 2 conductors + 3 + 1 radiation.
    ASSERT_EQ(net.conductors.size(), 8u);
    EXPECT_NEAR(net.conductors[3].value, 1.5, 1e-15);    // k·A/L
    EXPECT_NEAR(net.conductors[4].value, 0.125, 1e-15);  // A·F
    EXPECT_EQ(net.conductors[4].emissivity.value_or(-1), 0.9);
    EXPECT_FALSE(net.conductors[7].emissivity.has_value());  // the network's parameter
    ASSERT_EQ(net.solar.size(), 1u);
    EXPECT_EQ(net.solar[0].absorptivity.value_or(-1), 0.5);
}

TEST(ThermalDescription, WithoutADescriptionTheReferenceTank) {
    ScratchFolder dir;
    ThermalRig rig(
        dir.write("s.leme", "model Net : ThermalNetwork\n  Thermal_P_Emissivity = 0.5\n"));
    ASSERT_TRUE(rig.ok()) << rig.firstError();
    EXPECT_EQ(rig.value("Net.Thermal_Y_Temperature"), 273.15);
    EXPECT_NE(rig.sim->findField("Net.Thermal_P_Boundary_Space"), nullptr);
    EXPECT_NE(rig.sim->findField("Net.Thermal_U_Load_Heater"), nullptr);
}

TEST(ThermalDescription, ErrorsNameFileLineAndColumn) {
    ScratchFolder dir;
    const std::string m = "model N : ThermalNetwork\n";
    EXPECT_EQ(errorOf(dir, m + "  nod T capacitance 1 temperature 300\n"),
              "s.leme:2:3: error: unknown network line \"nod\" (expected node, boundary, chain, "
              "conductor, radiation, solar, earth or load; a field is set with FIELD = VALUE)");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance -1 temperature 300\n"),
              "s.leme:2:22: error: capacitance must be greater than 0, got -1");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 temperature hot\n"),
              "s.leme:2:36: error: temperature: expected a number, got \"hot\"");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1\n"),
              "s.leme:2:3: error: node needs temperature (node NAME capacitance C temperature T, "
              "or node NAME density RHO cp CP (volume V | sphere R) temperature T)");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 colour red temperature 3\n"),
              "s.leme:2:24: error: unknown option \"colour\" (expected capacitance, density, cp, "
              "volume, sphere, temperature)");
    EXPECT_EQ(
        errorOf(dir, m + "  node T capacitance 1 temperature 3\n  node T capacitance 1 "
                         "temperature 3\n"),
        "s.leme:3:8: error: duplicate node T (first declared at " + dir.path() + "/s.leme:2)");
    EXPECT_EQ(
        errorOf(dir, m + "  node T capacitance 1 temperature 3\n  radiation T Space area 1\n"),
        "s.leme:3:15: error: unknown node Space (declare it above with node, boundary or "
        "chain)");
    EXPECT_EQ(
        errorOf(dir, m + "  chain T 5 length 1 area 1 conductivity 1 density 1 cp 1 "
                         "temperature 3\n  boundary Sky 3\n  radiation T.4..T.6 Sky area 1\n"),
        "s.leme:4:13: error: unknown node T.6 in the range T.4..T.6");
    EXPECT_EQ(
        errorOf(dir, m + "  chain T 5 length 1 area 1 conductivity 1 density 1 cp 1 "
                         "temperature 3\n  boundary Sky 3\n  radiation T.4..U.5 Sky area 1\n"),
        "s.leme:4:13: error: a range of nodes is PREFIX.i..PREFIX.j with i <= j, got "
        "T.4..U.5");
    EXPECT_EQ(errorOf(dir, m + "  chain T zero length 1 area 1 conductivity 1 density 1 cp 1 "
                               "temperature 3\n"),
              "s.leme:2:11: error: chain: expected a node count from 1 to 1000000, got \"zero\"");
    EXPECT_EQ(errorOf(dir, m + "  boundary A 3\n  boundary B 4\n  node T capacitance 1 "
                               "temperature 3\n  conductor A B 1\n"),
              "s.leme:5:13: error: a conductor between two boundary nodes (A, B) carries nothing "
              "the network solves");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 temperature 3\n  conductor T T 1\n"),
              "s.leme:3:13: error: a conductor joins two different nodes (T twice)");
    EXPECT_EQ(
        errorOf(dir, m + "  node T capacitance 1 temperature 3\n  boundary S 3\n"
                         "  radiation T S area 1 sphere 2\n"),
        "s.leme:4:3: error: give one of area or sphere (radiation NODES NODE (area A | sphere "
        "R) [view F] [emissivity E] (σ·ε·A·F))");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 temperature 3\n  boundary S 3\n"
                               "  radiation T S area 1 emissivity 1.5\n"),
              "s.leme:4:35: error: emissivity must be in [0, 1], got 1.5");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 temperature 3\n  boundary S 3\n"
                               "  solar S area 1\n"),
              "s.leme:4:9: error: sunlight on the boundary node S changes nothing: its "
              "temperature is fixed");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 temperature 3\n  boundary S 3\n"
                               "  earth S area 1\n"),
              "s.leme:4:9: error: Earth loads on the boundary node S change nothing: its "
              "temperature is fixed");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 temperature 3\n  earth T area 1 view 0\n"),
              "s.leme:3:23: error: view must be in (0, 1], got 0");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 temperature 3\n  earth T view 0.5\n"),
              "s.leme:3:3: error: give one of area or sphere (earth NODES (area A | sphere R) "
              "[view F] [absorptivity A] [emissivity E])");
    EXPECT_EQ(errorOf(dir, m + "  node T capacitance 1 temperature 3\n  load Heat.er T 1\n"),
              "s.leme:3:8: error: load name Heat.er must be letters, digits and _ (it names the "
              "input Thermal_U_Load_Heat.er)");
    EXPECT_EQ(errorOf(dir, m + "  boundary Deep.Space 3\n"),
              "s.leme:2:12: error: boundary name Deep.Space must be letters, digits and _ (it "
              "names the field Thermal_P_Boundary_Deep.Space)");
    EXPECT_EQ(errorOf(dir, m + "  boundary Space 3\n"),
              "s.leme:1:1: error: a thermal network needs at least one diffusion node (node or "
              "chain lines in its block)");
    // Fields are still set in the block, and a model that takes no description says so.
    EXPECT_EQ(errorOf(dir, m + "  Thermal_P_Emissivity = 2\n"),
              "s.leme:2:26: error: N.Thermal_P_Emissivity: 2 is outside the range [0, 1]");
    EXPECT_EQ(errorOf(dir, "model G : Gain\n  Gain_P_Gain 2\n"),
              "s.leme:2:15: error: expected FIELD = VALUE");
}

TEST(ThermalDescription, EveryErrorOfTheBlockIsReported) {
    ScratchFolder dir;
    ThermalRig rig(dir.write("s.leme",
                             "model N : ThermalNetwork\n"
                             "  node T capacitance 0 temperature 300\n"
                             "  node U capacitance 1 temperature 300\n"
                             "  conductor U V 1\n"
                             "  load L W\n"));
    ASSERT_FALSE(rig.ok());
    ASSERT_EQ(rig.errors.size(), 3u);
    EXPECT_NE(rig.errors[0].find("s.leme:2:"), std::string::npos);
    EXPECT_NE(rig.errors[1].find("s.leme:4:15: error: unknown node V"), std::string::npos);
    EXPECT_NE(rig.errors[2].find("s.leme:5:10: error: unknown node W"), std::string::npos);
}

}  // namespace leme
