#pragma once
// The base of every simulation model, after SMP2's managed model. The lifecycle the kernel drives:
//   Publish    - expose fields and entry points (Publisher)
//   Configure  - parameters from the scenario are set; derive what depends on them
//   Connect    - services (logger, time keeper, event manager) are available
//   Initialise - compute the initial state and outputs
// A composite model owns child models; their paths are "Parent/Child".
//
// Time: the events scheduled at time t bring a model to t. A model that integrates advances from
// the time it last ran to time().simulationTime(), so it stays right at any rate it is scheduled
// at, including a rate changed while running.

#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kernel/entry_point.h"
#include "kernel/field.h"
#include "kernel/persist.h"
#include "kernel/publisher.h"
#include "kernel/result.h"

namespace leme {

class Logger;
class TimeKeeper;
class EventManager;
struct FieldLink;

struct Services {
    Logger& logger;
    TimeKeeper& time;
    EventManager& events;
};

// "output is computed from sources", as a model declares it in Publish. Names are the model's
// own fields ("Sun_Y_Position_J") or a child's ("CSS1.CSS_Y_Current"); the output may be a
// child's input the model feeds ("CSS1.CSS_U_SunVector_B").
struct DeclaredDependency {
    std::string output;
    std::vector<std::string> sources;
};

class Model : public ForcingListener {
  public:
    explicit Model(std::string name);
    ~Model() override;
    Model(const Model&) = delete;
    Model& operator=(const Model&) = delete;

    const std::string& name() const { return name_; }
    std::string path() const;
    const std::string& typeName() const { return typeName_; }
    Model* parent() const { return parent_; }
    const std::vector<std::unique_ptr<Model>>& children() const { return children_; }
    const std::vector<std::unique_ptr<Field>>& fields() const { return fields_; }
    // One of this model's own fields by name; a missing one is a programming error (throws),
    // for composites wiring their children in configure().
    Field& field(const std::string& name) const;
    const std::vector<std::unique_ptr<EntryPoint>>& entryPoints() const { return entryPoints_; }
    const std::vector<DeclaredDependency>& declaredDependencies() const { return dependencies_; }
    // The field of a declared name: own ("Name") or a child's ("Child.Name"); nullptr if none.
    Field* findRelativeField(const std::string& name) const;

    // Lifecycle, called by the kernel in this order.
    virtual void publish(Publisher& publisher) = 0;
    virtual void configure() {}
    virtual void connect() {}
    virtual void initialise() {}

    // Snapshots: published state fields are saved by the kernel; a model saves here only what it
    // keeps privately (last run time, integrator memory, random generators), in a fixed order.
    virtual void store(StateWriter& /*writer*/) const {}
    virtual void restore(StateReader& /*reader*/) {}

    // Algorithm experimentation (thesis 6.10): a model whose code can change while the
    // simulation runs (a script) loads it again here, between instants, keeping its fields.
    // A non-empty `expectedHash` (a replayed journal's) refuses other code. On success
    // `loadedHash` is the content hash of the code now running; on failure the previous code
    // goes on. The default: this model has no code to reload.
    virtual bool canReloadCode() const { return false; }
    // True when the code's source changed since it was loaded (a script file saved): the
    // simulator then reloads it after the instant, journaled. Asked after every instant of a
    // model that can reload, so it must be cheap (a script model looks at its file's time at
    // most a few times a second).
    virtual bool codeChanged() { return false; }
    virtual Result reloadCode(const std::string& /*expectedHash*/, std::string& /*loadedHash*/) {
        return Result::failure(path() + " has no code to reload (a script model has)");
    }
    // The content hash of the code the scenario loaded (a script's; empty for a compiled
    // model). Part of the scenario's identity: a session or snapshot recorded with other code
    // is refused rather than replayed with code that never ran in it.
    virtual std::string scenarioCodeHash() const { return {}; }

    // Kernel side: runs before each of this model's entry points. Copies the incoming links and
    // re-applies forced inputs and parameters (thesis Fig 5.9).
    void prepareInputs();
    void addIncomingLink(const FieldLink& link);
    // Removes the links into `destination` (only the one into `element` when given).
    void removeIncomingLinks(const Field* destination, std::optional<std::size_t> element);
    const std::vector<FieldLink>& incomingLinks() const { return incoming_; }
    void forcingChanged(Field& field) override;
    void attach(const Services* services, std::string typeName);

  protected:
    Model& addChild(std::unique_ptr<Model> child);
    Logger& logger() const;
    const TimeKeeper& time() const;
    EventManager& events() const;

    // What readers see of one of this model's own published variables: the forced value where
    // its field is forced, else the member itself. A model computes an output B from an output
    // A of its own through effective(A), so forcing A moves B (the rule in docs/design.md).
    // An unforced model pays one comparison.
    template <typename T>
    T effective(const T& member) const {
        if (forcedOutputs_ == 0) return member;
        const Field* f = fieldAt(&member);
        if (!f || !f->anyForced() || f->byteSize() != sizeof(T)) return member;
        T value;
        std::memcpy(static_cast<void*>(&value), f->effectiveData(), sizeof(T));
        return value;
    }
    const Field* fieldAt(const void* member) const;

  private:
    friend class Publisher;

    std::string name_;
    std::string typeName_;
    Model* parent_ = nullptr;
    const Services* services_ = nullptr;
    std::vector<std::unique_ptr<Model>> children_;
    std::vector<std::unique_ptr<Field>> fields_;
    std::vector<std::unique_ptr<EntryPoint>> entryPoints_;
    std::vector<FieldLink> incoming_;
    std::vector<Field*> forcedInputs_;  // inputs and parameters with any element forced
    std::size_t forcedOutputs_ = 0;     // outputs with any element forced
    std::vector<DeclaredDependency> dependencies_;
};

}  // namespace leme
