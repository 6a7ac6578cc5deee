#pragma once
// A published operation of a model that the scheduler (or a steering trigger) can run.

#include <cstdint>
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
    std::uint64_t runs = 0;  // how many times it ran (breakpoints on entry points watch this)
};

}  // namespace leme
