// leme-cli sessions that record outputs (issue 22): run --session-fields adds fields to the
// state fields a session records, export writes them, a branch records the same, and an export
// of a field the session did not record says how to record it.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/cli/cli_support.h"

namespace {

const std::string kTesting = LEME_SOURCE_DIR "/scenarios/testing";

fs::path freshSession(const std::string& name) {
    const fs::path dir = scratch() / name;
    fs::remove_all(dir);
    return dir;
}

}  // namespace

TEST(CliSessions, SessionFieldsAreRecordedExportedAndKeptByBranches) {
    const fs::path session = freshSession("outputs");
    CliResult run = cli("run " + kTesting + " --until 20 --set Spring.Osc_Y_Velocity=2 --session " +
                        session.string() + " --session-fields 'Spring.Osc_Y_Energy,Ticks.Cnt_Y_*'");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.err.find("records"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("more from --session-fields"), std::string::npos) << run.err;
    EXPECT_NE(
        readFile(session / "session.txt").find("\nfields Spring.Osc_Y_Energy,Ticks.Cnt_Y_*\n"),
        std::string::npos);
    const auto recorded = lines(readFile(session / "nodes" / "0" / "fields.txt"));
    for (const char* path : {"Spring.Osc_Y_Position", "Spring.Osc_Y_Energy", "Ticks.Cnt_Y_Even",
                             "Ticks.Cnt_Y_Weighted"}) {
        EXPECT_NE(std::find(recorded.begin(), recorded.end(), path), recorded.end()) << path;
    }

    // The exported output agrees with the same run's CSV recording.
    const fs::path straight = scratch() / "outputs-straight.csv";
    ASSERT_EQ(cli("run " + kTesting + " --until 20 --set Spring.Osc_Y_Velocity=2 --record " +
                  straight.string() + " --fields Spring.Osc_Y_Energy,Ticks.Cnt_Y_Even")
                  .exitCode,
              0);
    const fs::path csv = scratch() / "outputs.csv";
    CliResult exported =
        cli("export " + session.string() +
            " --node 0 --fields Spring.Osc_Y_Energy,Ticks.Cnt_Y_Even --csv " + csv.string());
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    EXPECT_EQ(exported.err.find("warning"), std::string::npos) << exported.err;
    EXPECT_EQ(readFile(csv), readFile(straight));

    // A branch records the same fields, so its composed history exports them too.
    CliResult branch = cli("branch " + session.string() + " --from 0 --at 10 --until 15");
    ASSERT_EQ(branch.exitCode, 0) << branch.err;
    EXPECT_EQ(readFile(session / "nodes" / "0.1" / "fields.txt"),
              readFile(session / "nodes" / "0" / "fields.txt"));
    const fs::path branchCsv = scratch() / "outputs-branch.csv";
    CliResult fromBranch =
        cli("export " + session.string() + " --node 0.1 --fields Spring.Osc_Y_Energy --csv " +
            branchCsv.string());
    ASSERT_EQ(fromBranch.exitCode, 0) << fromBranch.err;
    const auto rows = lines(readFile(branchCsv));
    ASSERT_EQ(rows.size(), 152u);  // header + 0 .. 15 s at 10 Hz
    EXPECT_EQ(rows[0], "time,Spring.Osc_Y_Energy");
    // Unsteered, the branch is its parent: the same energy at 15 s.
    EXPECT_EQ(rows[151], lines(readFile(straight))[151].substr(0, rows[151].size()));

    // branch chooses no fields of its own.
    CliResult refused = cli("branch " + session.string() +
                            " --from 0 --at 10 --session-fields Sensor.Gain_Y_Output");
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("records the fields its parent records"), std::string::npos)
        << refused.err;
}

TEST(CliSessions, ExportOfAFieldNotRecordedSaysHowToRecordIt) {
    const fs::path session = freshSession("state-only");
    CliResult run = cli("run " + kTesting + " --until 5 --session " + session.string());
    ASSERT_EQ(run.exitCode, 0) << run.err;
    // At --session time: what is recorded, and how to record more.
    EXPECT_NE(run.err.find("state fields; to export outputs too"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("--session-fields GLOB[,GLOB...]"), std::string::npos) << run.err;

    const fs::path csv = scratch() / "state-only.csv";
    CliResult output = cli("export " + session.string() +
                           " --node 0 --fields Spring.Osc_Y_Energy --csv " + csv.string());
    EXPECT_EQ(output.exitCode, 2);
    EXPECT_NE(output.err.find("Spring.Osc_Y_Energy, which session " + session.string() +
                              " does not record"),
              std::string::npos)
        << output.err;
    // The command it gives records the field: the root's journal replays the run.
    const std::string marker = "run it again with  leme-cli ";
    const auto at = output.err.find(marker);
    ASSERT_NE(at, std::string::npos) << output.err;
    std::string command = output.err.substr(at + marker.size());
    command = command.substr(0, command.find('\n'));
    EXPECT_NE(command.find("--journal " + (session / "nodes" / "0" / "journal.txt").string()),
              std::string::npos)
        << command;
    EXPECT_NE(command.find("--session-fields 'Spring.Osc_Y_Energy'"), std::string::npos) << command;
    const fs::path again = freshSession("again");
    const auto placeholder = command.find("NEW_DIR");
    ASSERT_NE(placeholder, std::string::npos);
    command.replace(placeholder, 7, again.string());
    CliResult rerun = cli(command);
    ASSERT_EQ(rerun.exitCode, 0) << command << "\n" << rerun.err;
    ASSERT_EQ(cli("export " + again.string() + " --node 0 --fields Spring.Osc_Y_Energy --csv " +
                  csv.string())
                  .exitCode,
              0);
    EXPECT_EQ(lines(readFile(csv)).size(), 52u);  // header + 0 .. 5 s

    // A glob naming recorded and unrecorded fields exports the recorded ones, with a warning.
    CliResult partial = cli("export " + session.string() +
                            " --node 0 --fields 'Spring.Osc_Y_*' --csv " + csv.string());
    ASSERT_EQ(partial.exitCode, 0) << partial.err;
    EXPECT_NE(partial.err.find("warning: --fields: \"Spring.Osc_Y_*\" matches Spring.Osc_Y_Energy"),
              std::string::npos)
        << partial.err;
    EXPECT_EQ(lines(readFile(csv))[0], "time,Spring.Osc_Y_Position,Spring.Osc_Y_Velocity");

    // A glob that matches no field at all says so.
    CliResult unknown =
        cli("export " + session.string() + " --node 0 --fields 'Sprung.*' --csv " + csv.string());
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.err.find("no field matches \"Sprung.*\""), std::string::npos) << unknown.err;
}

TEST(CliSessions, SessionFieldsAreCheckedBeforeTheFolderIsMade) {
    const fs::path session = freshSession("typo");
    CliResult typo = cli("run " + kTesting + " --until 1 --session " + session.string() +
                         " --session-fields 'Spring.Osc_Y_Enrgy'");
    EXPECT_EQ(typo.exitCode, 2);
    EXPECT_NE(typo.err.find("--session-fields: no field matches \"Spring.Osc_Y_Enrgy\""),
              std::string::npos)
        << typo.err;
    EXPECT_FALSE(fs::exists(session));
    CliResult alone = cli("run " + kTesting + " --until 1 --session-fields 'Spring.*'");
    EXPECT_EQ(alone.exitCode, 2);
    EXPECT_NE(alone.err.find("--session-fields goes with --session DIR"), std::string::npos)
        << alone.err;
}

// Issue 22: a refused branch leaves the session exactly as it was: no empty node in the tree,
// whether the journal, a --print-final glob or a --break rule is what it refuses.
TEST(CliSessions, ARefusedBranchLeavesTheSessionAsItWas) {
    const fs::path session = freshSession("refused-branch");
    ASSERT_EQ(cli("run " + kTesting + " --until 5 --session " + session.string()).exitCode, 0);
    const std::string tree = cli("tree " + session.string()).out;
    const fs::path early = scratch() / "early.jnl";
    std::ofstream(early) << "1 set Spring.Osc_P_Mass 4\n";  // before the branch time
    const std::string branch = "branch " + session.string() + " --from 0 --at 2 --until 3";
    for (const std::string& bad :
         {" --journal " + early.string(), std::string(" --print-final Spring.Osc_Y_Positon"),
          std::string(" --break 'Spring.Nope > 1'")}) {
        const CliResult r = cli(branch + bad);
        EXPECT_EQ(r.exitCode, 2) << bad;
        EXPECT_EQ(cli("tree " + session.string()).out, tree) << bad;
    }
    // The glob typo gets the closest name.
    const CliResult typo = cli(branch + " --print-final Spring.Osc_Y_Positon");
    EXPECT_NE(typo.err.find("did you mean Spring.Osc_Y_Position?"), std::string::npos) << typo.err;
    // And a good branch still works after them.
    EXPECT_EQ(cli(branch).exitCode, 0);
    EXPECT_NE(cli("tree " + session.string()).out, tree);
}
