#include "python/embed/script_runtime.h"

#include <pybind11/embed.h>

#include <mutex>

namespace py = pybind11;

namespace leme::python {

namespace {

// Kept in Python: compile() and traceback already know files and lines.
constexpr const char* kSupport = R"PY(
import hashlib, traceback, types

def content_hash(source):
    return hashlib.sha256(source).hexdigest()[:16]

def load(path, source, name):
    """The script run as a fresh module, as `import` would, with its own file name."""
    code = compile(source, path, "exec")
    module = types.ModuleType(name)
    module.__file__ = path
    exec(code, module.__dict__)
    return module

def error_line(kind, value, trace, path):
    if isinstance(value, SyntaxError) and value.filename == path:
        return value.lineno or 0
    line = 0
    for frame in traceback.extract_tb(trace):
        if frame.filename == path:
            line = frame.lineno
    return line

def describe_error(kind, value, trace, path):
    line = error_line(kind, value, trace, path)
    text = "".join(traceback.format_exception(kind, value, trace)).rstrip()
    return line, f"{path}:{line}: {kind.__name__}: {value}\n{text}"

def declaration_line(source, name):
    """The first line that names a field or entry point in quotes, for errors about it."""
    for number, line in enumerate(source.decode(errors="replace").splitlines(), 1):
        if f'"{name}"' in line or f"'{name}'" in line:
            return number
    return 0
)PY";

}  // namespace

void ensureInterpreter() {
    static std::once_flag started;
    std::call_once(started, [] {
        if (Py_IsInitialized()) return;  // inside python: the leme module
        // No signal handlers: Ctrl-C stays the host program's.
        py::initialize_interpreter(false);
        PyEval_SaveThread();  // release the GIL; each call takes it
    });
}

py::module_& scriptSupport() {
    // Leaked on purpose: it lives as long as the interpreter, which is never finalised here.
    static py::module_* support = [] {
        auto* m = new py::module_(py::module_::create_extension_module(
            "_leme_script_support", nullptr, new py::module_::module_def));
        py::exec(kSupport, m->attr("__dict__"));
        return m;
    }();
    return *support;
}

std::string contentHash(const std::string& source) {
    return scriptSupport().attr("content_hash")(py::bytes(source)).cast<std::string>();
}

std::string describeError(py::error_already_set& error, const std::string& scriptPath, int* line) {
    try {
        auto described =
            scriptSupport()
                .attr("describe_error")(error.type(), error.value(), error.trace(), scriptPath)
                .cast<py::tuple>();
        if (line) *line = described[0].cast<int>();
        return described[1].cast<std::string>();
    } catch (const py::error_already_set&) {
        return scriptPath + ": " + error.what();
    }
}

}  // namespace leme::python
