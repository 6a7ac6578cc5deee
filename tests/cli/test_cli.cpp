// leme-cli as scripts and CI use it: exit codes, messages, CSV shape, final values.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct CliResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

fs::path scratch() {
    fs::path dir = fs::temp_directory_path() / ("leme-cli-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

CliResult cli(const std::string& args) {
    const fs::path errFile = scratch() / "stderr.txt";
    const std::string command = std::string(LEME_CLI) + " " + args + " 2>" + errFile.string();
    CliResult r;
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
    const int status = ::pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = readFile(errFile);
    return r;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream s(text);
    for (std::string line; std::getline(s, line);) out.push_back(line);
    return out;
}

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
    EXPECT_NE(r.err.find("Spring.Osc_P_Mass: -3 is outside the range"), std::string::npos)
        << r.err;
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
    EXPECT_NE(r.err.find(bad.string() + ":2:1: error: Ticks.Cnt_P_Increment: -5 is outside"),
              std::string::npos)
        << r.err;
}

TEST(Cli, WrittenJournalReplaysToTheSameFinalState) {
    const fs::path written = scratch() / "written.journal";
    const std::string finals = " --print-final '*'";
    CliResult first = cli("run " + kBaseline + " --until 3 --set Sensor.Gain_P_Gain=-1.25"
                          " --force Body.Spin_P_Rate_B[0]=0.3 --write-journal " +
                          written.string() + finals);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    CliResult replay = cli("run " + kBaseline + " --until 3 --journal " + written.string() + finals);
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
