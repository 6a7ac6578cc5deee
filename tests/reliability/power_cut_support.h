#pragma once
// What the power-cut tests share: scratch folders, the scenarios they run, how many kills a file
// kind gets. Free of the simulator's headers, which Qt's `emit` macro would break.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "kernel/sim_time.h"

namespace leme::testing {

// Enough kills to land in every phase of a write, few enough for the suite's time.
inline constexpr int kKills = 30;
inline constexpr int kProgramKills = 20;  // a leme-cli run each: slower
inline constexpr Nanoseconds kSecond = kNanosecondsPerSecond;

inline const std::string kTestingScenario = LEME_SOURCE_DIR "/scenarios/testing";
inline const std::string kBaselineScenario = LEME_SOURCE_DIR "/scenarios/baseline";

// A fresh folder for one test, removed at its end unless the test failed (to look into then).
// On the RAM file system when there is one: a kill tests the order of writes and renames, which
// is the same there, and its syncs cost nothing, so a disk kept busy by others does not slow it.
class ScratchFolder {
  public:
    explicit ScratchFolder(const std::string& name)
        : path_((std::filesystem::is_directory("/dev/shm")
                     ? std::filesystem::path("/dev/shm")
                     : std::filesystem::temp_directory_path()) /
                ("leme-power-cut-" + std::to_string(::getpid()) + "-" + name)) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchFolder() {
        std::error_code ec;
        if (!::testing::Test::HasFailure()) std::filesystem::remove_all(path_, ec);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;

    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  private:
    std::filesystem::path path_;
};

}  // namespace leme::testing
