#pragma once
// A published operation of a model that the scheduler (or a steering trigger) can run.

#include <functional>
#include <string>

namespace leme {

class Model;

struct EntryPoint {
    std::string name;
    std::string path;  // "Instance.EntryPoint"
    std::string description;
    std::function<void()> body;
    Model* owner = nullptr;
};

}  // namespace leme
