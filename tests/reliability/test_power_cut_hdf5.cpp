// Power-cut safety of the HDF5 files leme-cli writes (issue 21): `run --record FILE.h5` and
// `export --h5 FILE` write beside the target and rename at the end (hdf5io/h5_file.h), because
// an HDF5 file cut short does not open at all. Killed at a random moment, FILE must be the
// previous complete file, its table read through the HDF5 library bit for bit the same.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <iostream>

#include "tests/reliability/kill_at_random.h"
#include "tests/reliability/power_cut_support.h"

namespace leme::testing {

namespace {

namespace fs = std::filesystem;

// The /records table's bytes as the HDF5 library reads them; "" when the file does not open.
std::string recordsOf(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) return "";
    std::string bytes;
    const hid_t set = H5Dopen2(file, "/records", H5P_DEFAULT);
    if (set >= 0) {
        const hid_t stored = H5Dget_type(set);
        const hid_t type = H5Tget_native_type(stored, H5T_DIR_ASCEND);
        const hid_t space = H5Dget_space(set);
        bytes.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)) *
                     H5Tget_size(type));
        if (H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) bytes.clear();
        H5Sclose(space);
        H5Tclose(type);
        H5Tclose(stored);
        H5Dclose(set);
    }
    H5Fclose(file);
    return bytes;
}

ino_t inodeOf(const std::string& path) {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0 ? info.st_ino : 0;
}

// Kills `command` (which writes `file`) again and again: `file` must keep `reference`'s table.
void killAndCheck(std::uint32_t seed, const std::vector<std::string>& command,
                  const std::string& file, std::chrono::microseconds runTime,
                  const std::string& reference) {
    KillAtRandom killer(seed);
    int replaced = 0;
    for (int kill = 0; kill < kProgramKills; ++kill) {
        const ino_t before = inodeOf(file);
        std::string error;
        ASSERT_TRUE(killer.killProgram(runTime * 5 / 4, command, error)) << error;
        ASSERT_EQ(recordsOf(file), reference)
            << "kill " << kill << ": " << file << " does not hold the complete table";
        replaced += inodeOf(file) != before;
    }
    std::cout << file << ": " << killer.killed() << " kills, " << replaced
              << " times replaced by a complete new file\n";
    EXPECT_GE(killer.killed(), kProgramKills / 2);
}

}  // namespace

TEST(PowerCut, KilledHdf5RecordingLeavesThePreviousFile) {
    const ScratchFolder dir("h5-record");
    const std::string file = (dir / "run.h5").string();
    const std::vector<std::string> command{LEME_CLI,  "run",      kTestingScenario,
                                           "--until", "1000",     "--record",
                                           file,      "--fields", "Spring.*,Body.*,Sensor.*"};
    std::chrono::microseconds runTime;
    ASSERT_TRUE(timeProgram(command, runTime));  // the previous good file
    const std::string reference = recordsOf(file);
    ASSERT_FALSE(reference.empty());
    killAndCheck(2107, command, file, runTime, reference);
}

TEST(PowerCut, KilledHdf5ExportLeavesThePreviousFile) {
    const ScratchFolder dir("h5-export");
    const std::string session = (dir / "session").string(), file = (dir / "out.h5").string();
    std::chrono::microseconds runTime;
    ASSERT_TRUE(runProgram({LEME_CLI, "run", kTestingScenario, "--until", "1000", "--session",
                            session, "--session-fields", "Sensor.*"},
                           runTime));
    const std::vector<std::string> command{
        LEME_CLI, "export", session, "--node", "0", "--fields", "Spring.*,Body.*,Sensor.*",
        "--h5",   file};
    ASSERT_TRUE(timeProgram(command, runTime));
    const std::string reference = recordsOf(file);
    ASSERT_FALSE(reference.empty());
    killAndCheck(2108, command, file, runTime, reference);
}

}  // namespace leme::testing
