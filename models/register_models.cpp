#include "models/register_models.h"

#include "kernel/model_registry.h"
#include "models/testing/counter.h"
#include "models/testing/gain.h"
#include "models/testing/gain_chain.h"
#include "models/testing/harmonic_oscillator.h"
#include "models/testing/spinner.h"
#ifdef LEME_WITH_PYTHON
#include "python/embed/register_python.h"
#endif

namespace leme::models {

void registerTestingModels(ModelRegistry& registry) {
    registry.addType<HarmonicOscillator>("HarmonicOscillator",
                                         "mass on a spring, propagated exactly");
    registry.addType<Gain>("Gain", "y = gain * u + bias");
    registry.addType<Spinner>("Spinner", "attitude at a constant body rate");
    registry.addType<Counter>("Counter", "counts steps; a field of every type");
    registry.addType<GainChain>("GainChain", "composite: two Gain children in series");
}

void registerAllModels(ModelRegistry& registry) {
    registerTestingModels(registry);
    registerDynamicsModels(registry);
    registerEnvironmentModels(registry);
    registerIlluminationModels(registry);
    registerObcModels(registry);
    registerHitlModels(registry);
    registerThermalModels(registry);
#ifdef LEME_WITH_PYTHON
    python::registerPythonModels(registry);
#endif
}

}  // namespace leme::models
