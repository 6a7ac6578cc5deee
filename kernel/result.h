#pragma once
// The outcome of a command: applied, or refused with a message that says why.

#include <string>
#include <utility>

namespace leme {

struct Result {
    bool ok = true;
    std::string message;

    static Result success(std::string note = {}) { return {true, std::move(note)}; }
    static Result failure(std::string why) { return {false, std::move(why)}; }
    explicit operator bool() const { return ok; }
};

}  // namespace leme
