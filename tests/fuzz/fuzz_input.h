#pragma once
// What every fuzz harness shares: the libFuzzer entry point's signature, and the input as text
// or as a file, for the parsers that read files (scenario files and their includes).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace leme::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// A folder of this process's own, for inputs a parser must read from disk. In memory (/dev/shm)
// where there is one: on ext4 a file rewritten in place is flushed to the disk when closed, which
// made the scenario and session harnesses wait on the disk for most of each execution.
// Removed when the process exits normally (a crash leaves it, with the input that crashed).
inline const std::filesystem::path& scratchFolder() {
    struct Folder {
        std::filesystem::path path;
        Folder() {
            std::error_code ec;
            const std::filesystem::path shm("/dev/shm");
            const bool inMemory =
                std::filesystem::is_directory(shm, ec) && ::access(shm.c_str(), W_OK) == 0;
            path = (inMemory ? shm : std::filesystem::temp_directory_path()) /
                   ("leme-fuzz-" + std::to_string(::getpid()));
            std::filesystem::create_directories(path);
        }
        ~Folder() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    };
    static const Folder folder;
    return folder.path;
}

inline std::string writeScratchFile(const std::string& name, std::string_view text) {
    const std::string path = (scratchFolder() / name).string();
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(text.data(), std::streamsize(text.size()));
    return path;
}

}  // namespace leme::fuzz
