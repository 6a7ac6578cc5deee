// The thesis's steering acts from leme-cli, as a user types them (issue 13): a forced Sun, a
// forced eclipse flag and a forced sensor current reach the sensors, from the command line and
// from a journal; `deps` and `describe` tell what a field touches; steering options apply in the
// order given.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "tests/cli/cli_support.h"

namespace {

const std::string kScenario = LEME_SOURCE_DIR "/scenarios/baseline";

// "Path = [a,b,c]" lines of --print-final, by path.
std::map<std::string, std::vector<double>> finals(const std::string& out) {
    std::map<std::string, std::vector<double>> values;
    for (const std::string& line : lines(out)) {
        const auto eq = line.find(" = ");
        if (eq == std::string::npos) continue;
        std::string text = line.substr(eq + 3);
        std::vector<double> numbers;
        if (text == "true" || text == "false") {
            numbers.push_back(text == "true" ? 1 : 0);
        } else {
            for (char& c : text) {
                if (c == '[' || c == ']' || c == ',') c = ' ';
            }
            std::stringstream s(text);
            for (double x; s >> x;) numbers.push_back(x);
        }
        values[line.substr(0, eq)] = numbers;
    }
    return values;
}

fs::path journalFile(const std::string& name, const std::string& text) {
    const fs::path path = scratch() / name;
    std::ofstream(path) << text;
    return path;
}

// +Y sensors: CSS1, CSS2, CSS5, CSS6 (the vertex signs in css_assembly_shadow.cpp).
constexpr int kPlusY[] = {0, 1, 4, 5};
constexpr int kMinusY[] = {2, 3, 6, 7};

void expectSunAtPlusY(const CliResult& r) {
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto v = finals(r.out);
    ASSERT_EQ(v["Sun.Sun_Y_Direction_J"].size(), 3u) << r.out;
    EXPECT_NEAR(v["Sun.Sun_Y_Direction_J"][1], 1.0, 1e-15);
    // The attitude is inertial at start: the Sun is at body +Y.
    EXPECT_NEAR(v["Sun_J2BF.FrameRot_Y_Vector_B"][1], 1.0, 1e-6);
    const auto& css = v["CSSAsbShadow.CSS_Y_Currents"];
    ASSERT_EQ(css.size(), 8u);
    for (int i : kPlusY) EXPECT_GT(css[i], 0.1) << "CSS" << i + 1 << " faces +Y";
    for (int i : kMinusY) EXPECT_EQ(css[i], 0.0) << "CSS" << i + 1 << " faces -Y";
}

const std::string kSunFields =
    " --print-final 'Sun.Sun_Y_Direction_J,Sun_J2BF.FrameRot_Y_Vector_B,"
    "CSSAsbShadow.CSS_Y_Currents,SAG1.SAG_Y_Angle'";

TEST(CliSteering, AForcedSunLightsThePlusYSensorsAndTurnsTheArrays) {
    const CliResult nominal = cli("run " + kScenario + " --until 60" + kSunFields);
    ASSERT_EQ(nominal.exitCode, 0) << nominal.err;
    const CliResult forced = cli("run " + kScenario + " --until 0.1" +
                                 " --force 'Sun.Sun_Y_Position_J=[0,1.496e11,0]'" + kSunFields);
    expectSunAtPlusY(forced);
    // From a journal, the same act at time 0.
    const fs::path j = journalFile("sun.jnl", "0 force Sun.Sun_Y_Position_J [0,1.496e11,0]\n");
    expectSunAtPlusY(cli("run " + kScenario + " --until 0.1 --journal " + j.string() + kSunFields));
    // The arrays follow the determined Sun: after a minute their angle is not the nominal one.
    const CliResult later = cli("run " + kScenario + " --until 60" +
                                " --force 'Sun.Sun_Y_Position_J=[0,1.496e11,0]'" + kSunFields);
    ASSERT_EQ(later.exitCode, 0) << later.err;
    EXPECT_NE(finals(later.out)["SAG1.SAG_Y_Angle"], finals(nominal.out)["SAG1.SAG_Y_Angle"]);
}

TEST(CliSteering, AnEclipseForcedFalseGivesFullSunlightInTheUmbra) {
    // The baseline is in the Earth's umbra from about 1900 s to 3900 s.
    const std::string fields =
        " --print-final 'Eclipse.Eclipse_Y_Status,Eclipse.Eclipse_Y_ShadowFraction,"
        "SunIrradiance.SunIrr_Y_Irradiance,SunIrradiance.SunIrr_P_SolarConstant,"
        "Sun.Sun_Y_Position_J,SCDynamics.SCDyn_Y_Position_J'";
    const CliResult dark = cli("run " + kScenario + " --until 3000" + fields);
    ASSERT_EQ(dark.exitCode, 0) << dark.err;
    ASSERT_EQ(finals(dark.out)["Eclipse.Eclipse_Y_ShadowFraction"], std::vector<double>{1.0});
    ASSERT_EQ(finals(dark.out)["SunIrradiance.SunIrr_Y_Irradiance"], std::vector<double>{0.0});

    const fs::path j = journalFile("eclipse.jnl", "0 force Eclipse.Eclipse_Y_Status false\n");
    for (const std::string& how :
         {std::string(" --force Eclipse.Eclipse_Y_Status=false"), " --journal " + j.string()}) {
        const CliResult lit = cli("run " + kScenario + " --until 3000" + how + fields);
        ASSERT_EQ(lit.exitCode, 0) << lit.err;
        auto v = finals(lit.out);
        EXPECT_EQ(v["Eclipse.Eclipse_Y_ShadowFraction"], std::vector<double>{0.0});
        const auto& sun = v["Sun.Sun_Y_Position_J"];
        const auto& sc = v["SCDynamics.SCDyn_Y_Position_J"];
        ASSERT_EQ(sun.size(), 3u);
        ASSERT_EQ(sc.size(), 3u);
        const double distance = std::hypot(sun[0] - sc[0], sun[1] - sc[1], sun[2] - sc[2]);
        const double au = 149597870700.0;  // IAU 2012
        const double expected =
            v["SunIrradiance.SunIrr_P_SolarConstant"][0] * (au / distance) * (au / distance);
        EXPECT_NEAR(v["SunIrradiance.SunIrr_Y_Irradiance"][0], expected, 1e-9 * expected) << how;
        // 20 March: the Earth is 0.996 AU from the Sun (Astronomical Almanac), 1361 W/m^2 at 1 AU.
        EXPECT_NEAR(expected, 1361 / (0.996 * 0.996), 2.0);
    }
}

TEST(CliSteering, AForcedSensorCurrentChangesTheSunDetermination) {
    const std::string fields =
        " --print-final 'CSSAsbShadow.CSS_Y_Currents,SunDet.SunDet_U_Currents,"
        "SunDet.SunDet_Y_SunVector_B'";
    const CliResult nominal = cli("run " + kScenario + " --until 600" + fields);
    ASSERT_EQ(nominal.exitCode, 0) << nominal.err;
    const fs::path j = journalFile("css.jnl", "0 force CSSAsbShadow/CSS1.CSS_Y_Current 0.9\n");
    for (const std::string& how : {std::string(" --force CSSAsbShadow/CSS1.CSS_Y_Current=0.9"),
                                   " --journal " + j.string()}) {
        const CliResult forced = cli("run " + kScenario + " --until 600" + how + fields);
        ASSERT_EQ(forced.exitCode, 0) << forced.err;
        auto v = finals(forced.out);
        EXPECT_EQ(v["CSSAsbShadow.CSS_Y_Currents"][0], 0.9) << how;
        EXPECT_EQ(v["SunDet.SunDet_U_Currents"][0], 0.9) << how;
        EXPECT_NE(v["SunDet.SunDet_Y_SunVector_B"],
                  finals(nominal.out)["SunDet.SunDet_Y_SunVector_B"]);
    }
}

TEST(CliSteering, DepsListsWhatAFieldAffectsThroughLinks) {
    const CliResult r = cli("deps " + kScenario + " Sun.Sun_Y_Position_J");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto affected = lines(r.out);
    auto has = [&](const std::string& path) {
        return std::find(affected.begin(), affected.end(), path) != affected.end();
    };
    EXPECT_TRUE(has("Sun.Sun_Y_Direction_J"));            // same model
    EXPECT_TRUE(has("Eclipse.Eclipse_U_SunPosition_J"));  // a link
    EXPECT_TRUE(has("CSSAsbShadow.CSS_Y_Currents"));      // downstream
    EXPECT_TRUE(has("SunDet.SunDet_Y_SunVector_B"));
    EXPECT_FALSE(has("Sun.Sun_Y_Position_J"));
    const CliResult bad = cli("deps " + kScenario + " Sun.Nothing");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("unknown field Sun.Nothing"), std::string::npos) << bad.err;
}

TEST(CliSteering, DescribeTellsEverythingAboutOneField) {
    const CliResult r = cli("describe " + kScenario + " SCDynamics.SCDyn_P_Solver");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("type         enum"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("RK4=0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("initial      RK4\n"), std::string::npos) << r.out;  // a name, not 0
    // Without SCENARIO, the baseline's field (the scenario Leme opens by default).
    const CliResult alone = cli("describe SCDynamics.SCDyn_P_Solver");
    EXPECT_EQ(alone.exitCode, 0) << alone.err;
    EXPECT_EQ(alone.out, r.out);
    const CliResult linked = cli("describe " + kScenario + " SunDet.SunDet_U_Currents");
    EXPECT_NE(
        linked.out.find("link in      CSSAsbShadow.CSS_Y_Currents -> SunDet.SunDet_U_Currents"),
        std::string::npos)
        << linked.out;
}

TEST(CliSteering, SteeringOptionsApplyInTheOrderGiven) {
    // A set on a forced field is refused (design.md), so the order decides.
    const CliResult refused = cli(
        "run " + kScenario + " --until 0 --force Sun.Sun_Y_Distance=3 --set Sun.Sun_Y_Distance=1");
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("is forced"), std::string::npos) << refused.err;
    const CliResult ok = cli("run " + kScenario +
                             " --until 0 --set SAG1.SAG_P_Side=1 --force SAG1.SAG_P_Side=-1"
                             " --print-final SAG1.SAG_P_Side");
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_NE(ok.out.find("SAG1.SAG_P_Side = -1"), std::string::npos) << ok.out;
}

TEST(CliSteering, LinkUnlinkAndRescheduleFromTheCommandLineAreJournaled) {
    const fs::path written = scratch() / "topology.jnl";
    const CliResult r = cli("run " + kScenario +
                            " --until 1 --unlink SunDet.SunDet_U_Currents"
                            " --link 'CSSAsbShadow.CSS_Y_Currents -> SunDet.SunDet_U_Currents'"
                            " --reschedule 'Dynamics 0.5' --write-journal " +
                            written.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto journal = lines(readFile(written));
    ASSERT_EQ(journal.size(), 4u) << readFile(written);
    EXPECT_NE(journal[1].find("unlink"), std::string::npos);
    EXPECT_NE(journal[2].find("-> SunDet.SunDet_U_Currents"), std::string::npos);
    EXPECT_NE(journal[3].find("reschedule Dynamics"), std::string::npos);
    // What it wrote reads back and runs.
    const CliResult replay = cli("run " + kScenario + " --until 1 --journal " + written.string());
    EXPECT_EQ(replay.exitCode, 0) << replay.err;
}

TEST(CliSteering, AJournalIsCheckedWholeAndEveryErrorHasItsColumn) {
    const fs::path j = journalFile("bad.jnl",
                                   "1 force Sun.Sun_Y_Distance 5\n"
                                   "2 set   Sun.Sun_Y_Distance 3\n"
                                   "3 set   Nope.X 1\n"
                                   "4 set   SCDynamics.SCDyn_P_Solver Foo\n");
    const CliResult r = cli("run " + kScenario + " --until 5 --journal " + j.string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad.jnl:2:9: error: Sun.Sun_Y_Distance is forced"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("bad.jnl:3:9: error: unknown field Nope.X"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bad.jnl:4:35: error: SCDynamics.SCDyn_P_Solver: \"Foo\" is not one"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("3 errors; nothing was run"), std::string::npos) << r.err;
}

// Issue 22's silent surprises: each now says what happened.
TEST(CliSteering, SurprisesAreReportedNotSilent) {
    // A set on an input a link overwrites lasts one step: a warning says so.
    const CliResult linked =
        cli("run " + kScenario + " --until 0.1 --set 'Sun_J2BF.FrameRot_U_Vector_J=[0,1,0]'");
    EXPECT_EQ(linked.exitCode, 0) << linked.err;
    EXPECT_NE(linked.err.find("warning: --set"), std::string::npos) << linked.err;
    EXPECT_NE(linked.err.find("is linked from Sun.Sun_Y_Direction_J"), std::string::npos)
        << linked.err;
    // An adapter's clamp is in the answer (docs/sessions.md: min 6478137 m).
    const CliResult clamped = cli("run " + kScenario + " --until 0 --set @SemiMajorAxis=7078");
    EXPECT_EQ(clamped.exitCode, 0) << clamped.err;
    EXPECT_NE(clamped.err.find("clamped 7078 -> 6478137"), std::string::npos) << clamped.err;
    // A snapshot time the run never reaches.
    const fs::path never = scratch() / "never.snap";
    const CliResult late = cli("run " + kScenario + " --until 1 --snapshot-at 5=" + never.string());
    EXPECT_EQ(late.exitCode, 0) << late.err;
    EXPECT_NE(late.err.find("after --until 1; no snapshot taken"), std::string::npos) << late.err;
    EXPECT_FALSE(fs::exists(never));
    // A typo in a path gets the closest name.
    const CliResult typo = cli("run " + kScenario + " --until 0 --set SAG1.SAG_P_Widht=1");
    EXPECT_EQ(typo.exitCode, 2);
    EXPECT_NE(typo.err.find("did you mean SAG1.SAG_P_Width?"), std::string::npos) << typo.err;
}

// The whole-journal check follows forcing element by element, and by whole names only.
TEST(CliSteering, TheJournalCheckFollowsForcingPerElement) {
    const fs::path ok = journalFile("elements.jnl",
                                    "1 force   Sun.Sun_Y_Position_J [1,2,3]\n"
                                    "2 unforce Sun.Sun_Y_Position_J[1]\n"
                                    "3 set     Sun.Sun_Y_Position_J[1] 5\n");
    const CliResult released = cli("run " + kScenario + " --until 4 --journal " + ok.string());
    EXPECT_EQ(released.exitCode, 0) << released.err;
    const fs::path held = journalFile("prefix.jnl",
                                      "1 force   Sun.Sun_Y_Distance 5\n"
                                      "2 unforce Sun.Sun_Y\n"
                                      "3 set     Sun.Sun_Y_Distance 3\n");
    const CliResult r = cli("run " + kScenario + " --until 4 --journal " + held.string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("prefix.jnl:3:"), std::string::npos) << r.err;  // still forced at 3
}

}  // namespace
