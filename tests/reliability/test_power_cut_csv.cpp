// Power-cut safety of the CSV files leme-cli writes (issue 21). `run --record FILE.csv` streams
// rows (append-only): killed at a random moment, the file must be the start of the whole
// recording, byte for byte, so every complete line is intact and only the last can be cut.
// `export --csv` replaces the file whole: killed at any moment, it must be the previous export.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "tests/reliability/kill_at_random.h"
#include "tests/reliability/power_cut_support.h"

namespace leme::testing {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> recordCommand(const std::string& file) {
    return {LEME_CLI, "run",      kTestingScenario,          "--until", "1000", "--record",
            file,     "--fields", "Spring.*,Body.*,Sensor.*"};
}

}  // namespace

TEST(PowerCut, KilledCsvRecordingKeepsEveryCompleteLine) {
    const ScratchFolder dir("csv-record");
    const std::string whole = (dir / "whole.csv").string(), file = (dir / "run.csv").string();
    std::chrono::microseconds runTime;
    ASSERT_TRUE(timeProgram(recordCommand(whole), runTime));
    std::string reference;
    ASSERT_TRUE(readFile(whole, reference));

    KillAtRandom killer(2105);
    int cutLines = 0;
    for (int kill = 0; kill < kProgramKills; ++kill) {
        std::string error;
        ASSERT_TRUE(killer.killProgram(runTime, recordCommand(file), error)) << error;
        std::string got;
        if (!readFile(file, got)) continue;  // killed before the file was made
        ASSERT_LE(got.size(), reference.size()) << "kill " << kill;
        ASSERT_EQ(got, reference.substr(0, got.size()))
            << "kill " << kill << ": not the start of the recording";
        cutLines += !got.empty() && got.back() != '\n';
    }
    std::cout << "csv recording: " << killer.killed() << " kills, " << cutLines
              << " ended in a cut line\n";
    EXPECT_GE(killer.killed(), kProgramKills / 2);
}

// At real time a row comes every 0.1 s: a killed run must still have its rows up to about a second
// before the kill, not wait in a buffer for kilobytes that take minutes to fill.
TEST(PowerCut, RealTimeCsvRecordingKilledLosesAtMostTheLastSecond) {
    const ScratchFolder folder("csv-real-time");
    const std::string file = (folder / "run.csv").string();
    std::chrono::microseconds took;
    std::vector<std::string> command{"/usr/bin/timeout", "-s", "KILL", "2.5"};
    for (const std::string& word : recordCommand(file)) command.push_back(word);
    command.insert(command.end(), {"--mode", "realtime"});
    EXPECT_FALSE(runProgram(command, took)) << "not killed";
    std::string got;
    ASSERT_TRUE(readFile(file, got));
    const std::string rows = got.substr(0, got.rfind('\n') + 1);  // what a reader keeps
    ASSERT_GT(std::count(rows.begin(), rows.end(), '\n'), 1) << "no row after the header";
    const double lastTime = std::atof(rows.c_str() + rows.rfind('\n', rows.size() - 2) + 1);
    EXPECT_GE(lastTime, 1.0) << "the last row written is at " << lastTime << " s";
}

TEST(PowerCut, KilledCsvExportLeavesThePreviousFile) {
    const ScratchFolder dir("csv-export");
    const std::string session = (dir / "session").string(), file = (dir / "out.csv").string();
    std::chrono::microseconds took;
    ASSERT_TRUE(runProgram({LEME_CLI, "run", kTestingScenario, "--until", "1000", "--session",
                            session, "--session-fields", "Sensor.*"},
                           took));
    const std::vector<std::string> command{
        LEME_CLI, "export", session, "--node", "0", "--fields", "Spring.*,Body.*,Sensor.*",
        "--csv",  file};
    ASSERT_TRUE(timeProgram(command, took));
    std::string reference;
    ASSERT_TRUE(readFile(file, reference));

    KillAtRandom killer(2106);
    for (int kill = 0; kill < kProgramKills; ++kill) {
        std::string error;
        ASSERT_TRUE(killer.killProgram(took * 5 / 4, command, error)) << error;
        std::string got;
        ASSERT_TRUE(readFile(file, got)) << file << ": gone after kill " << kill;
        ASSERT_EQ(got.size(), reference.size()) << "kill " << kill << ": half an export";
        ASSERT_EQ(got, reference) << "kill " << kill;
    }
    EXPECT_GE(killer.killed(), kProgramKills / 2);
}

}  // namespace leme::testing
