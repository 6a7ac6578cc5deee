#pragma once
// The model types written in Python (PythonModel), for registerAllModels.

namespace leme {
class ModelRegistry;
}

namespace leme::python {

void registerPythonModels(ModelRegistry& registry);

}  // namespace leme::python
