#pragma once
// PythonModel: a model written in Python (docs/python.md). Its script, named by Python_P_Script
// relative to the scenario file that sets it, declares fields, dependencies and entry points;
// they are ordinary fields (linkable, forcible, recorded, snapshotted), held in C++ memory that
// the script reads and writes through the object its entry points get. Hot reload (thesis 6.10,
// "source code change"): a saved file or a `reload` command swaps the new code in between two
// instants, keeping the field values; code that fails to load, or raises, holds the run with
// file:line and the traceback, and the code that ran before goes on.

#include <pybind11/pybind11.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "kernel/field_string.h"
#include "kernel/model.h"
#include "kernel/scenario_parser.h"
#include "python/embed/script_declaration.h"

namespace leme::python {

// One declared field's memory (the kernel's view points into it), and the numpy view the
// script gets of a vector, quaternion or array.
struct ScriptSlot {
    ScriptField declared;
    bool boolean = false;
    std::int32_t int32 = 0;
    std::int64_t int64 = 0;
    double number = 0.0;
    Eigen::Vector3d vector = Eigen::Vector3d::Zero();
    Eigen::Quaterniond quaternion = Eigen::Quaterniond::Identity();
    std::vector<double> array;
    pybind11::object view;

    double* doubles();  // the elements of a vector, quaternion or array
};

class PythonModel : public Model, public ScenarioDescribed {
  public:
    explicit PythonModel(std::string name);
    ~PythonModel() override;

    // ScenarioDescribed: the block takes FIELD = VALUE lines only; Python_P_Script is read here.
    std::vector<DescriptionError> describe(const std::vector<DescriptionLine>& lines,
                                           const SourceLocation& block) override;
    std::vector<DescriptionError> preview(const std::vector<const ScenarioStatement*>& sets,
                                          const SourceLocation& block) override;

    void publish(Publisher& publisher) override;
    void initialise() override;
    void store(StateWriter& writer) const override;
    void restore(StateReader& reader) override;

    bool canReloadCode() const override { return module_ != nullptr; }
    Result reloadCode(const std::string& expectedHash, std::string& loadedHash) override;
    bool codeChanged() override;
    std::string scenarioCodeHash() const override { return scenarioHash_; }

    const std::string& scriptPath() const { return scriptPath_; }
    const std::string& codeHash() const { return loadedHash_; }
    // For the script's field object.
    ScriptSlot* slot(const std::string& name);
    std::string fieldNames() const;
    const ScriptDeclaration& declaration() const { return declaration_; }
    double simulationSeconds() const;
    void logInfo(const std::string& text);

  private:
    struct Loaded;  // a module and its entry point functions
    // Reads, runs and declares the file; false with the reason (file:line: ..., traceback).
    bool load(Loaded& out, ScriptDeclaration& declaration, std::string& error) const;
    void call(std::size_t entryPoint);
    void noteFileState(const std::string& hash);

    FieldString script_;           // Python_P_Script, as the scenario wrote it
    FieldString codeHashField_;    // Python_Y_CodeHash
    FieldString scriptPathField_;  // Python_Y_ScriptPath
    std::int32_t reloads_ = 0;     // Python_Y_Reloads
    bool running_ = false;         // after Initialise: the script is fixed
    std::string scriptPath_;       // resolved against the scenario file's folder
    std::string loadedHash_;
    std::string scenarioHash_;  // the code loaded with the scenario, before any reload
    ScriptDeclaration declaration_;
    std::vector<std::unique_ptr<ScriptSlot>> slots_;
    std::unordered_map<std::string, ScriptSlot*> slotIndex_;
    std::unique_ptr<Loaded> module_;    // the code running
    std::unique_ptr<Loaded> previous_;  // the code before the last reload, until the new has run
    std::string pendingError_;          // the script's initialise() raised: the first call holds
    pybind11::object fieldsObject_;     // what entry points get
    // File watching: the last state of the file seen, looked at a few times a second.
    std::filesystem::file_time_type seenTime_{};
    std::uintmax_t seenSize_ = 0;
    std::string seenHash_;
    std::chrono::steady_clock::time_point nextLook_{};
};

}  // namespace leme::python
