// The `leme` Python module (docs/python.md): the kernel driven from Python. The same kernel,
// registry and journal as leme-cli, so the same journal gives the same bits either way.
//
//   import leme
//   sim = leme.Simulator("scenarios/baseline")
//   sim.run(until=10.0); sim.force("STR.STR_Y_Valid", False); sim.step()
//   sim["Controller.Ctrl_Y_PointingError"], sim.time

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <sstream>

#include "kernel/journal_check.h"
#include "kernel/literal.h"
#include "kernel/model_registry.h"
#include "kernel/path_glob.h"
#include "kernel/scenario_loader.h"
#include "kernel/snapshot_file.h"
#include "models/register_models.h"
#include "python/module/python_values.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace leme::python {

namespace {

const ModelRegistry& registry() {
    static const ModelRegistry r = [] {
        ModelRegistry made;
        models::registerAllModels(made);
        return made;
    }();
    return r;
}

Nanoseconds toNanoseconds(double seconds) {
    if (!(seconds >= 0.0)) throw py::value_error("a time in seconds >= 0");
    return secondsToNanoseconds(seconds);
}

// Fields sampled after the instants a recording is due at: numpy arrays when asked.
class Recording {
  public:
    Recording(std::vector<const Field*> fields, Nanoseconds every)
        : fields_(std::move(fields)), every_(every) {}

    void sample(Nanoseconds time) {
        if (every_ > 0) {
            if (!times_.empty() && time < nextDue_) return;
            nextDue_ = (time / every_ + 1) * every_;
        }
        times_.push_back(nanosecondsToSeconds(time));
        for (const Field* f : fields_) {
            for (std::size_t i = 0; i < f->count(); ++i) values_.push_back(f->elementAsDouble(i));
        }
    }
    py::array_t<double> time() const { return py::array_t<double>(times_.size(), times_.data()); }
    py::array_t<double> column(const std::string& path) const {
        std::size_t offset = 0;
        std::size_t width = 0;
        const Field* found = nullptr;
        for (const Field* f : fields_) {
            if (f->path() == path) {
                found = f;
                width = f->count();
                break;
            }
            offset += f->count();
        }
        if (!found) throw py::key_error(path + " is not recorded");
        std::size_t rowWidth = 0;
        for (const Field* f : fields_) rowWidth += f->count();
        const std::size_t rows = times_.size();
        py::array_t<double> out(
            width == 1 ? std::vector<py::ssize_t>{py::ssize_t(rows)}
                       : std::vector<py::ssize_t>{py::ssize_t(rows), py::ssize_t(width)});
        double* data = out.mutable_data();
        for (std::size_t r = 0; r < rows; ++r) {
            for (std::size_t c = 0; c < width; ++c) {
                data[r * width + c] = values_[r * rowWidth + offset + c];
            }
        }
        return out;
    }
    std::vector<std::string> paths() const {
        std::vector<std::string> names;
        for (const Field* f : fields_) names.push_back(f->path());
        return names;
    }
    std::size_t rows() const { return times_.size(); }

  private:
    std::vector<const Field*> fields_;
    Nanoseconds every_;
    Nanoseconds nextDue_ = 0;
    std::vector<double> times_;
    std::vector<double> values_;  // row after row, every element of every field
};

class PySimulator {
  public:
    PySimulator(const std::string& scenario, const std::optional<std::string>& epoch) {
        ScenarioOptions options;
        if (epoch) {
            options.epoch = parseUtc(*epoch);
            if (!options.epoch) throw py::value_error("bad UTC time " + *epoch);
        }
        LoadedScenario loaded = loadScenario(scenario, registry(), options);
        if (!loaded.simulator) {
            std::string text;
            for (const std::string& e : loaded.errors) text += (text.empty() ? "" : "\n") + e;
            throw py::value_error(text);
        }
        sim_ = std::move(loaded.simulator);
        sim_->logger().addListener(
            [this](const LogEntry& entry) { log_.push_back(formatLogEntry(entry)); });
        sim_->addInstantObserver([this](Nanoseconds t) {
            for (auto& r : recordings_) r->sample(t);
        });
    }

    // Without the GIL while instants run: a script model on a worker thread takes it itself.
    void run(double until) {
        Result r;
        {
            py::gil_scoped_release released;
            r = sim_->run(toNanoseconds(until));
        }
        check(r);
    }
    void step() {
        Result r;
        {
            py::gil_scoped_release released;
            r = sim_->step();
        }
        check(r);
    }
    double time() const { return nanosecondsToSeconds(sim_->simulationTime()); }

    py::object get(const std::string& path) const {
        auto [field, element] = address(path);
        return fieldValue(*field, element);
    }
    std::string text(const std::string& path) const {
        auto [field, element] = address(path);
        return element ? field->elementText(*element) : field->valueText();
    }
    void set(const std::string& path, const py::handle& value) {
        steer(SteeringAction::Set, path, value);
    }
    void force(const std::string& path, const py::handle& value) {
        steer(SteeringAction::Force, path, value);
    }
    void unforce(const std::string& path) { command("unforce", path); }
    void trigger(const std::string& path) { command("trigger", path); }
    void link(const std::string& from, const std::string& to) {
        command("link", from + " -> " + to);
    }
    void unlink(const std::string& to) { command("unlink", to); }
    void reschedule(const std::string& task, double period, double offset) {
        command("reschedule", task + " " + formatDouble(period) + " " + formatDouble(offset));
    }
    void reload(const std::string& instance) { command("reload", instance); }

    std::vector<std::string> fields(const std::string& glob) const {
        std::vector<std::string> paths;
        for (const Field* f : sim_->fieldsMatching(glob)) paths.push_back(f->path());
        return paths;
    }

    std::shared_ptr<Recording> record(const std::vector<std::string>& globs, double every) {
        std::vector<const Field*> chosen;
        for (const std::string& glob : globs) {
            auto matched = sim_->fieldsMatching(glob);
            if (matched.empty()) throw py::key_error("no field matches " + glob);
            chosen.insert(chosen.end(), matched.begin(), matched.end());
        }
        auto recording = std::make_shared<Recording>(std::move(chosen), toNanoseconds(every));
        recordings_.push_back(recording);
        return recording;
    }

    std::string journal() const { return formatJournal(sim_->journal()); }
    void writeJournal(const std::string& path) const {
        if (Result r = writeJournalFile(path, sim_->journal()); !r) {
            throw py::value_error(r.message);
        }
    }
    void replay(const std::string& path) {
        std::vector<JournalEntry> entries;
        const auto errors = checkJournalFile(*sim_, path, std::nullopt, entries);
        if (!errors.empty()) {
            std::string text;
            for (const std::string& e : errors) text += (text.empty() ? "" : "\n") + e;
            throw py::value_error(text);
        }
        sim_->scheduleJournal(std::move(entries), path);
    }

    py::bytes snapshot() const {
        const std::vector<std::byte> bytes = encodeSnapshot(*sim_);
        return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }
    void restore(const py::bytes& data) {
        const std::string raw = data;
        std::vector<std::byte> bytes(raw.size());
        std::memcpy(bytes.data(), raw.data(), raw.size());
        check(restoreSnapshot(*sim_, bytes, "snapshot"));
    }
    void saveSnapshot(const std::string& path) { check(storeSnapshotFile(*sim_, path)); }
    void loadSnapshot(const std::string& path) { check(restoreSnapshotFile(*sim_, path)); }
    const std::vector<std::string>& log() const { return log_; }

  private:
    static void check(const Result& r) {
        if (!r) throw std::runtime_error(r.message);
    }
    std::pair<const Field*, std::optional<std::size_t>> address(const std::string& path) const {
        auto a = parseFieldAddress(path);
        const Field* field = a ? sim_->findField(a->path) : nullptr;
        if (!field) throw py::key_error("unknown field " + path + sim_->suggestField(path));
        if (a->element && *a->element >= field->count()) {
            throw py::index_error(path + ": no element " + std::to_string(*a->element));
        }
        return {field, a->element};
    }
    void steer(SteeringAction action, const std::string& path, const py::handle& value) {
        auto [field, element] = address(path.starts_with("@") ? path : path);
        command(steeringActionName(action), path + " " + literalText(*field, value));
    }
    // The words as a journal line has them, through the journal's own reading.
    void command(const std::string& action, const std::string& arguments) {
        SteeringCommand c;
        std::size_t bad = 0;
        std::string why;
        if (!parseSteeringArguments(*parseSteeringAction(action), arguments, c, bad, why)) {
            throw py::value_error(action + " " + arguments + ": " + why);
        }
        const Result r = sim_->execute(c);
        if (!r) throw py::value_error(r.message);
    }

    std::unique_ptr<Simulator> sim_;
    std::vector<std::shared_ptr<Recording>> recordings_;
    std::vector<std::string> log_;
};

}  // namespace

}  // namespace leme::python

PYBIND11_MODULE(leme, m) {
    using leme::python::PySimulator;
    using leme::python::Recording;
    m.doc() = "Leme's simulation kernel driven from Python (docs/python.md)";
    py::class_<Recording, std::shared_ptr<Recording>>(m, "Recording",
                                                      "fields sampled as the simulation runs")
        .def_property_readonly("time", &Recording::time, "the sample times, seconds")
        .def("__getitem__", &Recording::column, "path"_a,
             "a field's samples: shape (n,) for a scalar, (n, elements) otherwise")
        .def("__len__", &Recording::rows)
        .def_property_readonly("fields", &Recording::paths);
    py::class_<PySimulator>(m, "Simulator", "a scenario, loaded and ready at time 0")
        .def(py::init<const std::string&, const std::optional<std::string>&>(), "scenario"_a,
             "epoch"_a = py::none())
        .def("run", &PySimulator::run, "until"_a, "run every instant up to and including `until` s")
        .def("step", &PySimulator::step, "run the next instant's events")
        .def_property_readonly("time", &PySimulator::time, "simulation time, seconds")
        .def("__getitem__", &PySimulator::get, "path"_a)
        .def("text", &PySimulator::text, "path"_a, "the value as leme-cli --print-final prints it")
        .def("set", &PySimulator::set, "path"_a, "value"_a)
        .def("force", &PySimulator::force, "path"_a, "value"_a)
        .def("unforce", &PySimulator::unforce, "path"_a)
        .def("trigger", &PySimulator::trigger, "path"_a)
        .def("link", &PySimulator::link, "source"_a, "destination"_a)
        .def("unlink", &PySimulator::unlink, "destination"_a)
        .def("reschedule", &PySimulator::reschedule, "task"_a, "period"_a, "offset"_a = 0.0)
        .def("reload", &PySimulator::reload, "instance"_a, "load a script model's code again")
        .def("fields", &PySimulator::fields, "glob"_a = "*")
        .def("record", &PySimulator::record, "fields"_a, "every"_a = 0.0,
             "sample fields (globs) after each instant, or every `every` s")
        .def_property_readonly("journal", &PySimulator::journal, "the journal's text so far")
        .def("write_journal", &PySimulator::writeJournal, "path"_a)
        .def("replay", &PySimulator::replay, "path"_a, "apply a journal as the clock reaches it")
        .def("snapshot", &PySimulator::snapshot, "the whole state, as bytes")
        .def("restore", &PySimulator::restore, "snapshot"_a)
        .def("save_snapshot", &PySimulator::saveSnapshot, "path"_a)
        .def("load_snapshot", &PySimulator::loadSnapshot, "path"_a)
        .def_property_readonly("log", &PySimulator::log, "the log's lines so far");
}
