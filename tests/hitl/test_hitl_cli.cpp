// The string field end to end through leme-cli with scenarios/hitl: listed as "string", set with
// --set, printed quoted by --print-final, written to and replayed from a journal, refused with
// file, line and field when a scenario gives a bad value. References: the texts written (identity)
// and the 255-character capacity of a string field.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/hitl/child_process.h"
#include "tests/hitl/run_output.h"

namespace leme {

namespace {

const std::string kHitl = std::string(LEME_SOURCE_DIR) + "/scenarios/hitl";

struct CliRun {
    int exit;
    std::string output;
};

CliRun cli(std::vector<std::string> args, const std::string& log) {
    args.insert(args.begin(), LEME_CLI);
    testing::ChildProcess p(args, testing::tempPath(log));
    const int exit = p.wait();
    return {exit, p.output()};
}

}  // namespace

TEST(HitlCli, DeviceIsAStringFieldSetPrintedAndJournaled) {
    const CliRun fields = cli({"fields", kHitl}, "fields.log");
    ASSERT_EQ(fields.exit, 0) << fields.output;
    EXPECT_NE(fields.output.find("ObcIF.ObcIF_P_Device\tstring\t"), std::string::npos);

    const std::string journal = testing::tempPath("device.journal");
    const CliRun run =
        cli({"run", kHitl, "--until", "1", "--mode", "realtime", "--set",
             "ObcIF.ObcIF_P_Device=/dev/leme-no-such-device", "--print-final",
             "ObcIF.ObcIF_P_Device,ObcIF.ObcIF_Y_Connected", "--write-journal", journal},
            "run.log");
    ASSERT_EQ(run.exit, 0) << run.output;
    EXPECT_NE(run.output.find("ObcIF.ObcIF_P_Device = \"/dev/leme-no-such-device\""),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("ObcIF.ObcIF_Y_Connected = false"), std::string::npos);
    // The link says why it cannot open the device, and the run went on.
    EXPECT_NE(run.output.find("cannot open /dev/leme-no-such-device"), std::string::npos)
        << run.output;

    std::ifstream in(journal);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    // As typed (a bare path reads back as the same text).
    EXPECT_NE(text.find("ObcIF.ObcIF_P_Device              /dev/leme-no-such-device"),
              std::string::npos)
        << text;
    const CliRun replay = cli({"run", kHitl, "--until", "0.2", "--journal", journal,
                               "--print-final", "ObcIF.ObcIF_P_Device"},
                              "replay.log");
    ASSERT_EQ(replay.exit, 0) << replay.output;
    EXPECT_NE(replay.output.find("ObcIF.ObcIF_P_Device = \"/dev/leme-no-such-device\""),
              std::string::npos);
}

TEST(HitlCli, BadStringValuesNameFileLineAndField) {
    const std::string file = testing::tempPath("bad.leme");
    {
        std::ofstream out(file);
        out << "include " << kHitl << "/scenario.leme\n"
            << "set ObcIF.ObcIF_P_Device = \"" << std::string(300, 'x') << "\"\n";
    }
    const CliRun run = cli({"validate", file}, "bad.log");
    EXPECT_EQ(run.exit, 2);
    EXPECT_NE(run.output.find(file + ":2:"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("ObcIF.ObcIF_P_Device"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("255"), std::string::npos) << run.output;

    const CliRun unclosed = cli(
        {"run", kHitl, "--until", "0", "--set", "ObcIF.ObcIF_P_Device=\"/dev/x"}, "unclosed.log");
    EXPECT_EQ(unclosed.exit, 2);
    EXPECT_NE(unclosed.output.find("closing quote"), std::string::npos) << unclosed.output;
}

}  // namespace leme
