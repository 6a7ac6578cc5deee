// Scenario files, loaded as the workbench loads them: parsed, includes followed, models made
// and checked. Every input either loads or is refused with errors; nothing crashes.
#include "kernel/model_registry.h"
#include "kernel/scenario_loader.h"
#include "models/register_models.h"
#include "tests/fuzz/fuzz_input.h"

using namespace leme;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ModelRegistry registry = [] {
        ModelRegistry r;
        models::registerAllModels(r);
        return r;
    }();
    const std::string path = fuzz::writeScratchFile("scenario.leme", fuzz::asText(data, size));
    LoadedScenario loaded = loadScenario(path, registry);
    (void)loaded;
    return 0;
}
