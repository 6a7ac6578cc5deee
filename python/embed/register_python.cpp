#include "python/embed/register_python.h"

#include "kernel/model_registry.h"
#include "python/embed/python_model.h"

namespace leme::python {

void registerPythonModels(ModelRegistry& registry) {
    registry.addType<PythonModel>(
        "PythonModel",
        "a model written in Python: Python_P_Script names the script that declares its fields "
        "and entry points (docs/python.md); it reloads when the file changes");
}

}  // namespace leme::python
