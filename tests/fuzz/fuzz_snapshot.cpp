// Snapshots restored into a loaded scenario (scenarios/testing): a corrupted or foreign
// snapshot is refused with the reason, and the simulator still runs.
#include <cstdlib>

#include "kernel/scenario_loader.h"
#include "kernel/snapshot_file.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/test_support.h"

using namespace leme;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static LoadedScenario loaded =
        loadScenario(std::string(LEME_SOURCE_DIR) + "/scenarios/testing", testing::allModels());
    if (!loaded.simulator) std::abort();
    const auto* bytes = reinterpret_cast<const std::byte*>(data);
    const std::vector<std::byte> snapshot(bytes, bytes + size);
    (void)restoreSnapshot(*loaded.simulator, snapshot, "fuzz.lsnap");
    return 0;
}
