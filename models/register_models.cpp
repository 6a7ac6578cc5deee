#include "models/register_models.h"

#include "kernel/model_registry.h"
#include "models/testing/counter.h"
#include "models/testing/gain.h"
#include "models/testing/gain_chain.h"
#include "models/testing/harmonic_oscillator.h"
#include "models/testing/spinner.h"

namespace leme::models {

namespace {
template <typename T>
ModelRegistry::Factory factoryOf() {
    return [](const std::string& name) { return std::make_unique<T>(name); };
}
}  // namespace

void registerTestingModels(ModelRegistry& registry) {
    registry.add("HarmonicOscillator", factoryOf<HarmonicOscillator>(),
                 "mass on a spring, propagated exactly");
    registry.add("Gain", factoryOf<Gain>(), "y = gain * u + bias");
    registry.add("Spinner", factoryOf<Spinner>(), "attitude at a constant body rate");
    registry.add("Counter", factoryOf<Counter>(), "counts steps; a field of every type");
    registry.add("GainChain", factoryOf<GainChain>(), "composite: two Gain children in series");
}

void registerAllModels(ModelRegistry& registry) {
    registerTestingModels(registry);
    registerDynamicsModels(registry);
    registerEnvironmentModels(registry);
    registerIlluminationModels(registry);
    registerObcModels(registry);
}

}  // namespace leme::models
