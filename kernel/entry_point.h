#pragma once
// A published operation of a model that the scheduler (or a steering trigger) can run.

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace leme {

class Model;

struct EntryPoint {
    std::string name;
    std::string path;  // "Instance.EntryPoint"
    std::string description;
    std::function<void()> body;
    Model* owner = nullptr;
    std::uint64_t runs = 0;  // how many times it ran (breakpoints on entry points watch this)

    // Work split into parts that threads may share (thesis 6.13: the albedo grid in bands).
    // body() prepares, then part(0) .. part(parts() - 1) run in any order or at once, then
    // finish() combines them in a fixed order, so the result never depends on who ran what.
    // Empty for an entry point that is one piece.
    std::function<std::size_t()> parts;
    std::function<void(std::size_t)> part;
    std::function<void()> finish;
    bool hasParts() const { return static_cast<bool>(parts); }

    // Entry points of the same model that may run at the same time as this one: the model
    // declares they touch disjoint memory (Publisher::independent). They share `inputsLock`,
    // held while the kernel copies the model's links into its inputs.
    std::vector<const EntryPoint*> independentOf;
    std::shared_ptr<std::mutex> inputsLock;
};

}  // namespace leme
