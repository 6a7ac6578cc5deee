// Scenario files, loaded as the workbench loads them: parsed, includes followed, models made
// and checked. Every input either loads or is refused with errors; nothing crashes.
#include "kernel/scenario_loader.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/test_support.h"

using namespace leme;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = fuzz::writeScratchFile("scenario.leme", fuzz::asText(data, size));
    LoadedScenario loaded = loadScenario(path, testing::allModels());
    (void)loaded;
    return 0;
}
