#pragma once
// A scenario and its scripts in a fresh temporary folder, for the PythonModel tests.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "tests/test_support.h"

namespace leme::testing {

class ScriptFolder {
  public:
    ScriptFolder() {
        static int serial = 0;
        dir_ = std::filesystem::temp_directory_path() /
               ("leme-python-" + std::to_string(::getpid()) + "-" + std::to_string(++serial));
        std::filesystem::create_directories(dir_);
    }
    ~ScriptFolder() { std::filesystem::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    // Writes a file; a rewrite gets a later modification time even on a coarse clock.
    void write(const std::string& name, const std::string& text) {
        const auto file = dir_ / name;
        const bool existed = std::filesystem::exists(file);
        const auto before = existed ? std::filesystem::last_write_time(file)
                                    : std::filesystem::file_time_type::min();
        std::ofstream(file, std::ios::trunc) << text;
        if (existed && std::filesystem::last_write_time(file) <= before) {
            std::filesystem::last_write_time(file, before + std::chrono::seconds(1));
        }
    }
    LoadedScenario load(const std::string& scenario = "scenario.leme") const {
        return loadScenario(path(scenario), allModels());
    }

  private:
    std::filesystem::path dir_;
};

// SHA-256 by another implementation than the model's (coreutils), first 16 hex digits.
inline std::string sha256Prefix(const std::string& file) {
    std::string command = "sha256sum '" + file + "'";
    std::FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[128] = {};
    std::string out;
    if (pipe && std::fgets(buffer, sizeof buffer, pipe)) out = buffer;
    if (pipe) ::pclose(pipe);
    return out.substr(0, 16);
}

// Lets the model's file watch (a look every 200 ms) see the next change.
inline void letTheWatchLook() { std::this_thread::sleep_for(std::chrono::milliseconds(250)); }

}  // namespace leme::testing
