#include "python/embed/python_model.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "kernel/logger.h"
#include "kernel/publisher.h"
#include "kernel/time_keeper.h"
#include "python/embed/script_runtime.h"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace leme::python {

struct PythonModel::Loaded {
    py::object module;
    std::vector<py::object> functions;  // in the declaration's entry point order
    std::string hash;
};

namespace {

// What a script's entry points get: its fields as attributes (f.PySun_Y_Valid = True), the
// vectors and arrays as numpy views onto the kernel's memory, plus the time and a log.
struct FieldsAccess {
    PythonModel* model;
};

ScriptSlot& slotOrRaise(FieldsAccess& self, const std::string& name) {
    ScriptSlot* slot = self.model->slot(name);
    if (!slot) {
        throw py::attribute_error(self.model->path() + " has no field " + name +
                                  " (FIELDS: " + self.model->fieldNames() + ")");
    }
    return *slot;
}

py::object readSlot(ScriptSlot& slot) {
    switch (slot.declared.type) {
        case FieldType::Bool:
            return py::bool_(slot.boolean);
        case FieldType::Int32:
        case FieldType::Enum:
            return py::int_(slot.int32);
        case FieldType::Int64:
            return py::int_(slot.int64);
        case FieldType::Double:
            return py::float_(slot.number);
        default:
            return slot.view;
    }
}

void writeSlot(ScriptSlot& slot, const py::handle& value) {
    const std::string& name = slot.declared.name;
    try {
        switch (slot.declared.type) {
            case FieldType::Bool:
                slot.boolean = value.cast<bool>();
                return;
            case FieldType::Int32:
            case FieldType::Enum: {
                const auto v = value.cast<std::int64_t>();
                if (v < INT32_MIN || v > INT32_MAX) throw py::value_error(name + ": out of int32");
                slot.int32 = static_cast<std::int32_t>(v);
                return;
            }
            case FieldType::Int64:
                slot.int64 = value.cast<std::int64_t>();
                return;
            case FieldType::Double:
                slot.number = value.cast<double>();
                return;
            default:
                break;
        }
    } catch (const py::cast_error&) {
        throw py::type_error(name + " takes a " +
                             fieldTypeName(slot.declared.type, slot.declared.count));
    }
    const auto array =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!array || static_cast<std::size_t>(array.size()) != slot.declared.count) {
        throw py::value_error(name + " takes " + std::to_string(slot.declared.count) + " numbers");
    }
    std::memmove(slot.doubles(), array.data(), slot.declared.count * sizeof(double));
}

void registerFieldsType() {
    static bool registered = false;  // with the GIL held
    if (registered) return;
    registered = true;
    py::class_<FieldsAccess>(scriptSupport(), "Fields")
        .def("__getattr__",
             [](FieldsAccess& self, const std::string& name) {
                 return readSlot(slotOrRaise(self, name));
             })
        .def("__setattr__",
             [](FieldsAccess& self, const std::string& name, const py::handle& value) {
                 writeSlot(slotOrRaise(self, name), value);
             })
        .def("__dir__",
             [](FieldsAccess& self) {
                 std::vector<std::string> names;
                 for (const ScriptField& f : self.model->declaration().fields)
                     names.push_back(f.name);
                 return names;
             })
        .def_property_readonly("time",
                               [](FieldsAccess& self) { return self.model->simulationSeconds(); })
        .def("log", [](FieldsAccess& self, const std::string& text) { self.model->logInfo(text); });
}

std::string readFile(const std::string& path, bool& ok) {
    std::ifstream in(path, std::ios::binary);
    ok = static_cast<bool>(in);
    return ok ? std::string(std::istreambuf_iterator<char>(in), {}) : std::string();
}

}  // namespace

double* ScriptSlot::doubles() {
    switch (declared.type) {
        case FieldType::Vector3:
            return vector.data();
        case FieldType::Quaternion:
            return quaternion.coeffs().data();
        case FieldType::DoubleArray:
            return array.data();
        default:
            return &number;
    }
}

PythonModel::PythonModel(std::string name) : Model(std::move(name)) {}

PythonModel::~PythonModel() {
    if (!module_ && !fieldsObject_) return;  // never loaded: no interpreter to talk to
    if (!Py_IsInitialized()) return;         // python is gone (the module's process exiting)
    py::gil_scoped_acquire gil;
    module_.reset();
    previous_.reset();
    fieldsObject_ = py::object();
    for (auto& slot : slots_) slot->view = py::object();
}

double PythonModel::simulationSeconds() const {
    return nanosecondsToSeconds(time().simulationTime());
}

void PythonModel::logInfo(const std::string& text) { logger().info(path(), text); }

ScriptSlot* PythonModel::slot(const std::string& name) {
    auto it = slotIndex_.find(name);
    return it == slotIndex_.end() ? nullptr : it->second;
}

std::string PythonModel::fieldNames() const {
    std::string names;
    for (const ScriptField& f : declaration_.fields) names += (names.empty() ? "" : ", ") + f.name;
    return names;
}

std::vector<DescriptionError> PythonModel::describe(const std::vector<DescriptionLine>& lines,
                                                    const SourceLocation& /*block*/) {
    std::vector<DescriptionError> errors;
    for (const DescriptionLine& line : lines) {
        errors.push_back(
            {line[0].where, "expected FIELD = VALUE (the fields come from the script)"});
    }
    return errors;
}

std::vector<DescriptionError> PythonModel::preview(
    const std::vector<const ScenarioStatement*>& sets, const SourceLocation& block) {
    const ScenarioStatement* chosen = nullptr;  // the last set wins, as it will after Publish
    for (const ScenarioStatement* st : sets) {
        if (st->tokens[0].text == name() + ".Python_P_Script") chosen = st;
    }
    if (!chosen) {
        return {{block,
                 "a PythonModel needs its script: Python_P_Script = \"file.py\" "
                 "(relative to the scenario file)"}};
    }
    if (!chosen->value.isString || chosen->value.items.empty()) {
        return {{chosen->valueWhere, "Python_P_Script takes a file name in double quotes"}};
    }
    fs::path file = chosen->value.items.front();
    if (file.is_relative()) file = fs::path(chosen->where.file).parent_path() / file;
    scriptPath_ = fs::absolute(file).lexically_normal().string();
    scriptPathField_.assign(scriptPath_);

    ensureInterpreter();
    py::gil_scoped_acquire gil;
    registerFieldsType();
    auto loaded = std::make_unique<Loaded>();
    std::string error;
    if (!load(*loaded, declaration_, error)) return {{chosen->valueWhere, error}};
    for (const ScriptField& declared : declaration_.fields) {
        auto s = std::make_unique<ScriptSlot>();
        s->declared = declared;
        const std::vector<double>& v = declared.initial;
        s->boolean = v[0] != 0.0;
        s->int32 = static_cast<std::int32_t>(v[0]);
        s->int64 = static_cast<std::int64_t>(v[0]);
        s->number = v[0];
        if (declared.type == FieldType::DoubleArray) s->array = v;
        if (declared.type == FieldType::Vector3) s->vector = Eigen::Vector3d(v[0], v[1], v[2]);
        if (declared.type == FieldType::Quaternion) {
            s->quaternion = Eigen::Quaterniond(v[3], v[0], v[1], v[2]);
        }
        if (declared.count > 1 || declared.type == FieldType::Vector3) {
            // A view onto the kernel's memory: the script reads and writes it in place.
            s->view = py::array_t<double>({static_cast<py::ssize_t>(declared.count)},
                                          {static_cast<py::ssize_t>(sizeof(double))}, s->doubles(),
                                          py::capsule(s->doubles()));
        }
        slotIndex_[declared.name] = s.get();
        slots_.push_back(std::move(s));
    }
    fieldsObject_ = py::cast(FieldsAccess{this});
    loadedHash_ = scenarioHash_ = loaded->hash;
    codeHashField_.assign(loadedHash_);
    module_ = std::move(loaded);
    noteFileState(loadedHash_);
    return {};
}

bool PythonModel::load(Loaded& out, ScriptDeclaration& declaration, std::string& error) const {
    bool ok = false;
    const std::string source = readFile(scriptPath_, ok);
    if (!ok) {
        error = scriptPath_ + ": cannot read the script";
        return false;
    }
    out.hash = contentHash(source);
    try {
        // Its folder on the path, so a script imports the files beside it.
        py::list path = py::module_::import("sys").attr("path");
        const std::string folder = fs::path(scriptPath_).parent_path().string();
        if (!path.contains(folder)) path.insert(0, folder);
        out.module =
            scriptSupport().attr("load")(scriptPath_, py::bytes(source), "leme_script_" + name());
    } catch (py::error_already_set& e) {
        error = describeError(e, scriptPath_);
        return false;
    }
    if (!readDeclaration(py::reinterpret_borrow<py::module_>(out.module), scriptPath_, source,
                         declaration, error)) {
        return false;
    }
    const py::dict entries = out.module.attr("ENTRY_POINTS");
    for (const ScriptEntryPoint& e : declaration.entryPoints) {
        py::object function = entries[py::str(e.name)];
        if (py::isinstance<py::tuple>(function)) function = function.cast<py::tuple>()[0];
        out.functions.push_back(function);
    }
    return true;
}

void PythonModel::publish(Publisher& p) {
    p.field("Python_P_Script", script_,
            {.description = "the script, relative to the scenario file that names it; it "
                            "declares the other fields",
             .kind = FieldKind::Parameter,
             .refusal = [this] {
                 return running_ ? std::string(
                                       "the script is chosen when the scenario is built; "
                                       "edit the file (it reloads) instead")
                                 : std::string();
             }});
    p.field("Python_Y_ScriptPath", scriptPathField_,
            {.description = "the script's file, absolute (what the workbench's script dock opens)",
             .kind = FieldKind::Output});
    p.field("Python_Y_CodeHash", codeHashField_,
            {.description = "the code running: first 16 hex digits of its SHA-256",
             .kind = FieldKind::Output});
    p.field("Python_Y_Reloads", reloads_,
            {.description = "reloads of the code since the scenario was built",
             .kind = FieldKind::Output,
             .min = 0});
    for (auto& s : slots_) {
        const FieldMeta& meta = s->declared.meta;
        const std::string& n = s->declared.name;
        switch (s->declared.type) {
            case FieldType::Bool:
                p.field(n, s->boolean, meta);
                break;
            case FieldType::Int32:
                p.field(n, s->int32, meta);
                break;
            case FieldType::Enum:
                p.enumeration(n, s->int32, meta);
                break;
            case FieldType::Int64:
                p.field(n, s->int64, meta);
                break;
            case FieldType::Double:
                p.field(n, s->number, meta);
                break;
            case FieldType::Vector3:
                p.field(n, s->vector, meta);
                break;
            case FieldType::Quaternion:
                p.field(n, s->quaternion, meta);
                break;
            default:
                p.array(n, s->array, meta);
                break;
        }
    }
    for (const DeclaredDependency& d : declaration_.dependencies) p.dependsOn(d.output, d.sources);
    for (std::size_t i = 0; i < declaration_.entryPoints.size(); ++i) {
        const ScriptEntryPoint& e = declaration_.entryPoints[i];
        p.entryPoint(
            e.name, [this, i] { call(i); }, e.description);
    }
}

void PythonModel::initialise() {
    running_ = true;
    if (!module_) return;
    py::gil_scoped_acquire gil;
    if (!py::hasattr(module_->module, "initialise")) return;
    try {
        module_->module.attr("initialise")(fieldsObject_);
    } catch (py::error_already_set& e) {
        // Initialise cannot fail; the first entry point holds the run with the reason.
        pendingError_ = describeError(e, scriptPath_);
        logger().error(path(), pendingError_);
    }
}

void PythonModel::call(std::size_t entryPoint) {
    if (!pendingError_.empty()) {
        std::string message;
        message.swap(pendingError_);
        throw std::runtime_error(message);
    }
    py::gil_scoped_acquire gil;
    try {
        module_->functions[entryPoint](fieldsObject_);
    } catch (py::error_already_set& e) {
        std::string message = describeError(e, scriptPath_);
        if (previous_) {
            // The new code raised before it ever ran through: the old one goes on.
            module_ = std::move(previous_);
            loadedHash_ = module_->hash;
            codeHashField_.assign(loadedHash_);
            message += "\n" + path() + ": back to the code that ran before (" + loadedHash_ +
                       ") until the script is fixed";
        }
        throw std::runtime_error(message);
    }
    previous_.reset();  // the new code has run: no going back to the old one
}

Result PythonModel::reloadCode(const std::string& expectedHash, std::string& loadedHash) {
    py::gil_scoped_acquire gil;
    auto fresh = std::make_unique<Loaded>();
    ScriptDeclaration declaration;
    std::string error;
    const bool loaded = load(*fresh, declaration, error);
    if (loaded || !fresh->hash.empty()) noteFileState(fresh->hash);  // retried when saved again
    if (loaded && !expectedHash.empty() && fresh->hash != expectedHash) {
        error = scriptPath_ + ": the file holds code " + fresh->hash +
                ", the journal's reload ran " + expectedHash +
                "; put that version back to replay it";
    } else if (loaded && declaration.signature() != declaration_.signature()) {
        error = scriptPath_ +
                ": the new code declares other fields or entry points; they are fixed while the "
                "scenario runs (build it again to change them)";
    } else if (loaded) {
        // The script's private state carries over through its persist hook. The hooks may write
        // the fields: a refused reload puts them back, so nothing of it is half-applied.
        StateWriter before;
        for (const auto& field : fields()) field->storeState(before);
        try {
            if (py::hasattr(module_->module, "persist") && py::hasattr(fresh->module, "restore")) {
                fresh->module.attr("restore")(fieldsObject_,
                                              module_->module.attr("persist")(fieldsObject_));
            }
        } catch (py::error_already_set& e) {
            error = describeError(e, scriptPath_);
            StateReader reader(before.bytes().data(), before.bytes().size());
            for (const auto& field : fields()) field->restoreState(reader);
        }
    }
    if (!error.empty()) {
        logger().error(path(), "reload refused, the code that ran goes on: " + error);
        return Result::failure(error);
    }
    if (!previous_) previous_ = std::move(module_);  // keep the last code that ran through
    module_ = std::move(fresh);
    loadedHash_ = module_->hash;
    codeHashField_.assign(loadedHash_);
    ++reloads_;
    logger().event(path(), "reloaded " + scriptPath_ + " (code " + loadedHash_ + ")");
    loadedHash = loadedHash_;
    return Result::success();
}

void PythonModel::noteFileState(const std::string& hash) {
    std::error_code ec;
    seenTime_ = fs::last_write_time(scriptPath_, ec);
    seenSize_ = fs::file_size(scriptPath_, ec);
    seenHash_ = hash;
}

bool PythonModel::codeChanged() {
    const auto now = std::chrono::steady_clock::now();
    if (now < nextLook_) return false;
    nextLook_ = now + std::chrono::milliseconds(200);
    std::error_code ec;
    const auto time = fs::last_write_time(scriptPath_, ec);
    if (ec) return false;
    const auto size = fs::file_size(scriptPath_, ec);
    if (ec || (time == seenTime_ && size == seenSize_)) return false;
    // Touched: changed only if the text did (an editor may save it unchanged).
    bool ok = false;
    const std::string source = readFile(scriptPath_, ok);
    if (!ok) return false;
    py::gil_scoped_acquire gil;
    const std::string hash = contentHash(source);
    seenTime_ = time;
    seenSize_ = size;
    if (hash == seenHash_) return false;
    seenHash_ = hash;
    return true;
}

void PythonModel::store(StateWriter& writer) const {
    writer.writeString(loadedHash_);
    if (!module_) {
        writer.write<std::uint8_t>(0);
        return;
    }
    py::gil_scoped_acquire gil;
    if (!py::hasattr(module_->module, "persist")) {
        writer.write<std::uint8_t>(0);
        return;
    }
    try {
        const py::object state = module_->module.attr("persist")(fieldsObject_);
        const auto bytes =
            py::module_::import("pickle").attr("dumps")(state, 4).cast<std::string>();
        writer.write<std::uint8_t>(1);
        writer.writeString(bytes);
    } catch (py::error_already_set& e) {
        throw std::runtime_error(path() + ": persist failed: " + describeError(e, scriptPath_));
    }
}

void PythonModel::restore(StateReader& reader) {
    const std::string hash = reader.readString();
    const bool hasState = reader.read<std::uint8_t>() != 0;
    const std::string bytes = hasState ? reader.readString() : std::string();
    if (hash != loadedHash_) {
        logger().warning(path(), "the snapshot was taken with code " + hash + "; code " +
                                     loadedHash_ + " runs now");
    }
    if (!hasState || !module_) return;
    py::gil_scoped_acquire gil;
    if (!py::hasattr(module_->module, "restore")) {
        logger().warning(path(),
                         "the snapshot holds the script's state, which this code has no "
                         "restore(f, state) to take");
        return;
    }
    try {
        module_->module.attr("restore")(
            fieldsObject_, py::module_::import("pickle").attr("loads")(py::bytes(bytes)));
    } catch (py::error_already_set& e) {
        throw std::runtime_error(path() + ": restore failed: " + describeError(e, scriptPath_));
    }
}

}  // namespace leme::python
