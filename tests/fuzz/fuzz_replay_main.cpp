// Without libFuzzer (the ordinary build): runs a harness over the files it is given, each
// file or every file in each folder, so the seed corpus and every input that once crashed
// (tests/fuzz/regressions/) stay a test in CTest.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "tests/fuzz/fuzz_input.h"

namespace fs = std::filesystem;

namespace {

int runOne(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    return LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                  bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
    int inputs = 0;
    for (int i = 1; i < argc; ++i) {
        const fs::path where(argv[i]);
        if (fs::is_directory(where)) {
            for (const auto& entry : fs::recursive_directory_iterator(where)) {
                if (!entry.is_regular_file()) continue;
                runOne(entry.path());
                ++inputs;
            }
        } else if (fs::exists(where)) {
            runOne(where);
            ++inputs;
        }
    }
    std::printf("%d inputs ran without a crash\n", inputs);
    return inputs > 0 ? 0 : 1;
}
