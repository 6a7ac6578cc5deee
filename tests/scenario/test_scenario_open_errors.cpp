// A scenario that cannot be opened says why, with the path (issue 22): missing, a folder
// without scenario.leme, a scenario.leme that is a folder, a path through a file, a file that
// cannot be read; an include likewise. Nothing is built.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "models/register_models.h"

namespace leme {

namespace {

namespace fs = std::filesystem;

class ScenarioOpenErrors : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("leme-scenario-open-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        models::registerAllModels(registry_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(dir_, ec);
    }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name) << text;
        return path(name);
    }
    // The single error of loading `scenario`, which must build nothing.
    std::string loadError(const std::string& scenario) {
        LoadedScenario loaded = loadScenario(scenario, registry_);
        EXPECT_FALSE(loaded.simulator) << scenario;
        EXPECT_EQ(loaded.errors.size(), 1u) << scenario;
        return loaded.errors.empty() ? std::string() : loaded.errors.front();
    }

    fs::path dir_;
    ModelRegistry registry_;
};

}  // namespace

TEST_F(ScenarioOpenErrors, AMissingPathSaysSo) {
    EXPECT_EQ(loadError(path("absent")),
              path("absent") + ": error: cannot open scenario file: no such file or folder");
    EXPECT_EQ(loadError(path("absent/scenario.leme")),
              path("absent/scenario.leme") +
                  ": error: cannot open scenario file: no such file or folder (" + path("absent") +
                  " does not exist either)");
    EXPECT_EQ(loadError(""), ": error: cannot open scenario file: the path is empty");
}

TEST_F(ScenarioOpenErrors, AFolderWithoutScenarioLemeIsNotAScenario) {
    fs::create_directories(dir_ / "empty");
    write("empty/other.leme", "model X : Gain\n");
    EXPECT_EQ(loadError(path("empty")),
              path("empty/scenario.leme") + ": error: cannot open scenario file: " + path("empty") +
                  " is a folder without a scenario.leme (a scenario is a folder holding "
                  "scenario.leme, or a .leme file)");
    // A folder named like a scenario file is a folder all the same.
    fs::create_directories(dir_ / "named.leme");
    EXPECT_NE(loadError(path("named.leme"))
                  .find(path("named.leme") + " is a folder without a scenario.leme"),
              std::string::npos);
}

// A folder opens as a stream that reads nothing: it used to load as an empty scenario.
TEST_F(ScenarioOpenErrors, AScenarioLemeThatIsAFolderIsRefused) {
    fs::create_directories(dir_ / "odd" / "scenario.leme");
    EXPECT_EQ(loadError(path("odd")), path("odd/scenario.leme") +
                                          ": error: cannot open scenario file: it is a folder, "
                                          "not a file");
    // Named directly it is a folder scenario, and holds no scenario.leme of its own.
    EXPECT_NE(loadError(path("odd/scenario.leme"))
                  .find(path("odd/scenario.leme") + " is a folder without a scenario.leme"),
              std::string::npos);
}

TEST_F(ScenarioOpenErrors, APathThroughAFileNamesTheFile) {
    const std::string file = write("plain.leme", "model X : Gain\n");
    EXPECT_EQ(loadError(file + "/scenario.leme"),
              file + "/scenario.leme: error: cannot open scenario file: " + file +
                  " is a file, not a folder");
}

TEST_F(ScenarioOpenErrors, AnIncludeThatIsAFolderSaysSo) {
    fs::create_directories(dir_ / "part.leme");
    const std::string main = write("main.leme", "model X : Gain\ninclude part.leme\n");
    EXPECT_EQ(loadError(main), main + ":2:9: error: cannot open included file " +
                                   path("part.leme") + ": it is a folder, not a file");
}

// Root reads any file, so a mode of 000 proves nothing there: as root a sysfs attribute that
// is write-only (the kernel refuses to read it even to root) stands in for it.
TEST_F(ScenarioOpenErrors, AFileThatCannotBeReadSaysWhy) {
    std::string unreadable;
    if (::geteuid() != 0) {
        unreadable = write("locked.leme", "model X : Gain\n");
        fs::permissions(unreadable, fs::perms::none);
    } else {
        std::error_code ec;
        for (const auto& bus : fs::directory_iterator("/sys/bus", ec)) {
            const fs::path candidate = bus.path() / "drivers_probe";
            if (std::FILE* f = std::fopen(candidate.c_str(), "r")) {
                std::fclose(f);
            } else if (errno == EACCES) {
                unreadable = candidate.string();
                break;
            }
        }
        if (unreadable.empty()) GTEST_SKIP() << "running as root with no unreadable file at hand";
    }
    EXPECT_EQ(loadError(unreadable),
              unreadable + ": error: cannot open scenario file: permission denied");
    // And the folder that holds it, when it is its scenario.leme.
    if (::geteuid() != 0) {
        fs::create_directories(dir_ / "locked");
        fs::rename(unreadable, dir_ / "locked" / "scenario.leme");
        EXPECT_EQ(
            loadError(path("locked")),
            path("locked/scenario.leme") + ": error: cannot open scenario file: permission denied");
    }
}

}  // namespace leme
