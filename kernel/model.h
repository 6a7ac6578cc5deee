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

#include <memory>
#include <string>
#include <vector>

#include "kernel/entry_point.h"
#include "kernel/field.h"
#include "kernel/persist.h"
#include "kernel/publisher.h"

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

    // Lifecycle, called by the kernel in this order.
    virtual void publish(Publisher& publisher) = 0;
    virtual void configure() {}
    virtual void connect() {}
    virtual void initialise() {}

    // Snapshots: published state fields are saved by the kernel; a model saves here only what it
    // keeps privately (last run time, integrator memory, random generators), in a fixed order.
    virtual void store(StateWriter& /*writer*/) const {}
    virtual void restore(StateReader& /*reader*/) {}

    // Kernel side: runs before each of this model's entry points. Copies the incoming links and
    // re-applies forced inputs and parameters (thesis Fig 5.9).
    void prepareInputs();
    void addIncomingLink(const FieldLink& link);
    void removeIncomingLinkTo(const Field* destination);
    void forcingChanged(Field& field) override;
    void attach(const Services* services, std::string typeName);

  protected:
    Model& addChild(std::unique_ptr<Model> child);
    Logger& logger() const;
    const TimeKeeper& time() const;
    EventManager& events() const;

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
};

}  // namespace leme
