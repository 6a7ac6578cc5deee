#pragma once
// The one CPython of the process, for the script models (docs/python.md). Started on first use,
// unless the process is Python itself (the `leme` module), and then left running: numpy does not
// survive a restart of the interpreter. The GIL is released between calls, so any thread (the
// workbench's simulation thread) takes it around one.

#include <pybind11/pybind11.h>

#include <string>

namespace leme::python {

// Starts the interpreter if there is none. Call without the GIL.
void ensureInterpreter();

// The helpers script models use (compiling a script, formatting its errors), written in Python;
// with the GIL held.
pybind11::module_& scriptSupport();

// The first 16 hex digits of the SHA-256 of `source`: the code's name in the journal.
std::string contentHash(const std::string& source);

// A Python error as "file:line: Type: message", then the traceback; `line` gets the line of
// `scriptPath` where it happened (the innermost frame in the script; 0 if none). With the GIL.
std::string describeError(pybind11::error_already_set& error, const std::string& scriptPath,
                          int* line = nullptr);

}  // namespace leme::python
