// leme-cli as scripts and CI use it: exit codes, messages, CSV shape, final values.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/cli/cli_support.h"

namespace {

const std::string kBaseline = LEME_SOURCE_DIR "/scenarios/testing";

}  // namespace

TEST(Cli, ValidateAcceptsTheBaseline) {
    CliResult r = cli("validate " + kBaseline);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("ok"), std::string::npos);
}

TEST(Cli, ValidateReportsFileLineColumnAndExits2) {
    const fs::path bad = scratch() / "bad.leme";
    std::ofstream(bad) << "model X : Gain\n  Gain_P_Gain = [1,2]\n";
    CliResult r = cli("validate " + bad.string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(bad.string() + ":2:17: error: X.Gain_P_Gain: expected a single double"),
              std::string::npos)
        << r.err;
}

TEST(Cli, FieldsListsPathTypeUnitKindDescription) {
    CliResult r = cli("fields " + kBaseline);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    bool found = false;
    for (const auto& line : lines(r.out)) {
        EXPECT_EQ(std::count(line.begin(), line.end(), '\t'), 4) << line;
        if (line.rfind("Body.Spin_P_Rate_B\t", 0) == 0) {
            EXPECT_EQ(line, "Body.Spin_P_Rate_B\tvector3\trad/s\tparameter\tbody rate, constant");
            found = true;
        }
    }
    EXPECT_TRUE(found);
    EXPECT_NE(r.out.find("Chain/G1.Gain_P_Gain\tdouble\t-\tparameter\t"), std::string::npos);
}

TEST(Cli, RunRecordsCsvWithOneColumnPerElement) {
    const fs::path csv = scratch() / "run.csv";
    CliResult r = cli("run " + kBaseline + " --until 10 --record " + csv.string() +
                      " --fields Spring.Osc_Y_Position,Body.Spin_Y_Attitude,Ticks.Cnt_Y_Even"
                      " --every 1");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto rows = lines(readFile(csv));
    ASSERT_EQ(rows.size(), 12u);  // header + t = 0, 1, ..., 10
    EXPECT_EQ(rows[0],
              "time,Spring.Osc_Y_Position,Body.Spin_Y_Attitude[0],Body.Spin_Y_Attitude[1],"
              "Body.Spin_Y_Attitude[2],Body.Spin_Y_Attitude[3],Ticks.Cnt_Y_Even");
    EXPECT_EQ(rows[1], "0,1,0,0,0,1,1");
    EXPECT_EQ(rows[11].substr(0, 3), "10,");
    // Full precision: the shortest text that reads back to the same double (cos(20) needs 16
    // significant digits), and the analytic value x = cos(w t), w = 2 rad/s.
    std::stringstream last(rows[11]);
    std::string time, position;
    std::getline(last, time, ',');
    std::getline(last, position, ',');
    EXPECT_GE(position.size(), 17u) << position;
    EXPECT_NEAR(std::stod(position), std::cos(20.0), 1e-12);
}

TEST(Cli, RunEveryStepByDefault) {
    const fs::path csv = scratch() / "steps.csv";
    CliResult r = cli("run " + kBaseline + " --until 1 --record " + csv.string() +
                      " --fields 'Chain/*.Gain_Y_Output'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto rows = lines(readFile(csv));
    ASSERT_EQ(rows.size(), 12u);  // header + 0, 0.1, ..., 1.0 (the counter's 0.5 is on the grid)
    EXPECT_EQ(rows[0], "time,Chain/G1.Gain_Y_Output,Chain/G2.Gain_Y_Output");
    EXPECT_EQ(rows[6].substr(0, 4), "0.5,");
}

TEST(Cli, SetAndForceApplyAtTimeZero) {
    CliResult r = cli("run " + kBaseline +
                      " --until 2 --set Spring.Osc_P_Mass=4 --force Ticks.Cnt_P_Increment=5"
                      " --print-final Spring.Osc_Y_Position,Ticks.Cnt_Y_Count");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // w = sqrt(4 / 4) = 1: x(2) = cos(2); the counter ran at 0.5 and 1.5.
    auto out = lines(r.out);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].rfind("Spring.Osc_Y_Position = ", 0), 0u);
    EXPECT_NEAR(std::stod(out[0].substr(24)), std::cos(2.0), 1e-12);
    EXPECT_EQ(out[1], "Ticks.Cnt_Y_Count = 10");
}

TEST(Cli, BadSetNamesTheFieldAndTheRuleAndExits2) {
    CliResult r = cli("run " + kBaseline + " --until 1 --set Spring.Osc_P_Mass=-3");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("Spring.Osc_P_Mass: -3 is outside the range"), std::string::npos) << r.err;
    r = cli("run " + kBaseline + " --set Spring.Nope=1");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("unknown field Spring.Nope"), std::string::npos) << r.err;
    r = cli("run " + kBaseline + " --set Body.Spin_P_Rate_B=[1,nan,0]");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("Body.Spin_P_Rate_B[1]: NaN and infinity are not allowed"),
              std::string::npos)
        << r.err;
}

TEST(Cli, JournalReplaysAndErrorsPointAtTheLine) {
    const fs::path journal = scratch() / "steer.journal";
    std::ofstream(journal) << "# time_s command path value\n"
                              "0.5  force  Ticks.Cnt_P_Increment  100\n"
                              "2.5  unforce Ticks.Cnt_P_Increment\n";
    CliResult r = cli("run " + kBaseline + " --until 4 --journal " + journal.string() +
                      " --print-final Ticks.Cnt_Y_Count");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, "Ticks.Cnt_Y_Count = 202\n");  // 100 at 0.5 and 1.5, then 1 at 2.5, 3.5

    const fs::path bad = scratch() / "bad.journal";
    std::ofstream(bad) << "1 set Ticks.Cnt_P_Increment 5\n2 set Ticks.Cnt_P_Increment -5\n";
    r = cli("run " + kBaseline + " --journal " + bad.string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(bad.string() + ":2:29: error: Ticks.Cnt_P_Increment: -5 is outside"),
              std::string::npos)
        << r.err;
}

TEST(Cli, WrittenJournalReplaysToTheSameFinalState) {
    const fs::path written = scratch() / "written.journal";
    const std::string finals = " --print-final '*'";
    CliResult first = cli("run " + kBaseline +
                          " --until 3 --set Sensor.Gain_P_Gain=-1.25"
                          " --force Body.Spin_P_Rate_B[0]=0.3 --write-journal " +
                          written.string() + finals);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    CliResult replay =
        cli("run " + kBaseline + " --until 3 --journal " + written.string() + finals);
    ASSERT_EQ(replay.exitCode, 0) << replay.err;
    EXPECT_EQ(first.out, replay.out);
}

TEST(Cli, UsageErrorsExit2) {
    EXPECT_EQ(cli("").exitCode, 2);
    EXPECT_EQ(cli("frobnicate " + kBaseline).exitCode, 2);
    EXPECT_EQ(cli("run " + kBaseline + " --mode warp").exitCode, 2);
    EXPECT_EQ(cli("run " + kBaseline + " --mode accelerated:2000").exitCode, 2);
    EXPECT_EQ(cli("run " + kBaseline + " --epoch yesterday").exitCode, 2);
    EXPECT_EQ(cli("run " + kBaseline + " --until -1").exitCode, 2);
    EXPECT_EQ(cli("run " + kBaseline + " --record x.csv").exitCode, 2);  // needs --fields
    EXPECT_EQ(cli("run " + kBaseline + " --print-final Nothing.Here").exitCode, 2);
    EXPECT_EQ(cli("validate /nonexistent/scenario").exitCode, 2);
    EXPECT_EQ(cli("--help").exitCode, 0);
}

// docs/models.md is generated from the published metadata: it must match the code.
TEST(Cli, ModelReferenceIsUpToDate) {
    CliResult r = cli("models");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, readFile(LEME_SOURCE_DIR "/docs/models.md"))
        << "docs/models.md is out of date: run  leme-cli models > docs/models.md";
    EXPECT_NE(r.out.find("`SCDyn_Y_Attitude_J` | quaternion"), std::string::npos);
}

TEST(Cli, BreakHoldsAndExitsThreeWithTheRule) {
    const fs::path held = scratch() / "held.snap";
    CliResult r = cli("run " + kBaseline +
                      " --until 100 --break 'Spring.Osc_Y_Position < -0.99' --print-final "
                      "Spring.Osc_Y_Position --snapshot-at break=" + held.string());
    ASSERT_EQ(r.exitCode, 3) << r.err;
    // The snapshot keeps the state where it fired: restored, it reads the same position.
    CliResult resumed = cli("run " + kBaseline + " --restore " + held.string() +
                            " --until 1.6 --print-final Spring.Osc_Y_Position");
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
    EXPECT_EQ(lines(resumed.out).at(0), lines(r.out).at(1));
    EXPECT_EQ(cli("run " + kBaseline + " --restore " + held.string() + " --until 1").exitCode, 2);
    auto out = lines(r.out);
    ASSERT_EQ(out.size(), 2u);
    // x = cos(2t) first below -0.99 at the instant t = 1.6 (cos(3.2) = -0.998).
    EXPECT_EQ(out[0], "break: Spring.Osc_Y_Position < -0.99 at t=1.6");
    EXPECT_NEAR(std::stod(out[1].substr(24)), std::cos(3.2), 1e-9);
    EXPECT_EQ(cli("run " + kBaseline + " --break 'Spring.Nope > 1'").exitCode, 2);
    EXPECT_EQ(cli("run " + kBaseline + " --break 'Spring.Osc_Y_Position >'").exitCode, 2);
}

TEST(Cli, SnapshotAtThenRestoreContinuesTheSame) {
    const fs::path snap = scratch() / "t5.snap";
    CliResult straight = cli("run " + kBaseline + " --until 9 --snapshot-at 5=" + snap.string() +
                             " --print-final '*'");
    ASSERT_EQ(straight.exitCode, 0) << straight.err;
    ASSERT_TRUE(fs::exists(snap));
    CliResult resumed =
        cli("run " + kBaseline + " --until 9 --restore " + snap.string() + " --print-final '*'");
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
    EXPECT_EQ(straight.out, resumed.out);
    // A damaged snapshot is refused with the reason.
    std::string bytes = readFile(snap);
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
    const fs::path bad = scratch() / "bad.snap";
    std::ofstream(bad, std::ios::binary) << bytes;
    CliResult refused = cli("run " + kBaseline + " --until 9 --restore " + bad.string());
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("checksum does not match"), std::string::npos) << refused.err;
}

TEST(Cli, SessionTreeBranchAndExport) {
    const fs::path session = scratch() / "session";
    fs::remove_all(session);
    CliResult run = cli("run " + kBaseline + " --until 120 --session " + session.string() +
                        " --title 'first run'");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const fs::path journal = scratch() / "branch.journal";
    std::ofstream(journal) << "60.5 force Spring.Osc_U_Force 2\n";
    CliResult branch =
        cli("branch " + session.string() + " --from 0 --at 60 --journal " + journal.string() +
            " --until 90 --title forced --note 'Force at 60.5 s'");
    ASSERT_EQ(branch.exitCode, 0) << branch.err;
    CliResult tree = cli("tree " + session.string());
    ASSERT_EQ(tree.exitCode, 0) << tree.err;
    EXPECT_EQ(tree.out,
              "# node\tparent\tspan_s\ttitle\n0\t-\t0-120\tfirst run\n0.1\t0\t60-90\tforced\n");
    EXPECT_EQ(readFile(session / "nodes" / "0.1" / "note.txt"), "Force at 60.5 s");
    const fs::path csv = scratch() / "export.csv";
    CliResult exported =
        cli("export " + session.string() + " --node 0.1 --fields 'Spring.*' --csv " + csv.string());
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    auto rows = lines(readFile(csv));
    ASSERT_EQ(rows.size(), 902u);  // header + 0 .. 90 s at 10 Hz
    EXPECT_EQ(rows[0], "time,Spring.Osc_Y_Position,Spring.Osc_Y_Velocity");
    EXPECT_EQ(rows[601].substr(0, 3), "60,");
    // Branching outside the node, from a missing node, or on a non-session fails.
    EXPECT_EQ(cli("branch " + session.string() + " --from 0 --at 500").exitCode, 2);
    EXPECT_EQ(cli("branch " + session.string() + " --from 0.7 --at 5").exitCode, 2);
    EXPECT_EQ(cli("tree " + scratch().string()).exitCode, 2);
    EXPECT_EQ(
        cli("export " + session.string() + " --node 0 --fields 'Sensor.*' --csv " + csv.string())
            .exitCode,
        2);  // not recorded (not state)
}

// Killed with SIGKILL in the middle of a run, the session opens again with everything up to the
// last complete chunk; a torn chunk at the end is skipped, not fatal.
TEST(Cli, ASessionKilledMidWriteOpensAgain) {
    const fs::path session = scratch() / "killed";
    fs::remove_all(session);
    const std::string command = std::string(LEME_CLI) + " run " + kBaseline +
                                " --until 100000 --mode accelerated:500 --session " +
                                session.string() + " 2>/dev/null & echo $!";
    FILE* pipe = ::popen(command.c_str(), "r");
    char pid[32] = {};
    ASSERT_TRUE(std::fgets(pid, sizeof pid, pipe));
    ::pclose(pipe);
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    ASSERT_EQ(std::system(("kill -9 " + std::string(pid)).c_str()), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));

    // Tear the end as a write cut short would.
    const fs::path frames = session / "nodes" / "0" / "frames.bin";
    ASSERT_TRUE(fs::exists(frames));
    { std::ofstream(frames, std::ios::binary | std::ios::app) << "LMCK\x05half a chunk"; }

    ASSERT_EQ(cli("tree " + session.string()).exitCode, 0);
    const fs::path csv = scratch() / "killed.csv";
    CliResult exported =
        cli("export " + session.string() + " --node 0 --fields 'Spring.*' --csv " + csv.string());
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    EXPECT_NE(exported.err.find("incomplete last chunk were skipped"), std::string::npos);
    auto rows = lines(readFile(csv));
    // At 500x for 2.5 s about 1250 s were simulated; chunks hold 10 s each.
    EXPECT_GT(rows.size(), 1000u);
    EXPECT_EQ(rows[1].substr(0, 2), "0,");
    // Branching from what was kept still works.
    EXPECT_EQ(cli("branch " + session.string() + " --from 0 --at 100 --until 110").exitCode, 0);
}

TEST(Cli, AutomaticSnapshotsEveryNSeconds) {
    const fs::path dir = scratch() / "auto";
    fs::remove_all(dir);
    CliResult r = cli("run " + kBaseline + " --until 25 --snapshot-every 10=" + dir.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "0.snap"));
    EXPECT_TRUE(fs::exists(dir / "10.snap"));
    EXPECT_TRUE(fs::exists(dir / "20.snap"));
    EXPECT_FALSE(fs::exists(dir / "30.snap"));
    // Each restores and continues to the same end as the straight run.
    CliResult straight = cli("run " + kBaseline + " --until 25 --print-final 'Spring.*'");
    CliResult resumed = cli("run " + kBaseline + " --until 25 --restore " +
                            (dir / "20.snap").string() + " --print-final 'Spring.*'");
    EXPECT_EQ(straight.out, resumed.out);
}
