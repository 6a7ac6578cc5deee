#pragma once
// The factory of models by type name, as the scenario names them ("HarmonicOscillator").
// Libraries register their types explicitly (static registrars vanish from static libraries).

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace leme {

class Model;

class ModelRegistry {
  public:
    using Factory = std::function<std::unique_ptr<Model>(const std::string& instanceName)>;

    void add(const std::string& typeName, Factory factory, std::string description);
    // The usual factory: a model type constructed from its instance name.
    template <typename ModelType>
    void addType(const std::string& typeName, std::string description) {
        add(
            typeName, [](const std::string& name) { return std::make_unique<ModelType>(name); },
            std::move(description));
    }
    bool contains(const std::string& typeName) const;
    // Returns null for an unknown type.
    std::unique_ptr<Model> create(const std::string& typeName,
                                  const std::string& instanceName) const;
    std::vector<std::string> typeNames() const;
    const std::string& description(const std::string& typeName) const;

  private:
    struct Entry {
        Factory factory;
        std::string description;
    };
    std::map<std::string, Entry> entries_;
};

}  // namespace leme
