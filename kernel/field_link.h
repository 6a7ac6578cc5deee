#pragma once
// A dataflow link from an output field to an input field of the same element type: the whole
// field (same type and size), or one element of each ("A.X[1] -> B.Y[0]"), so a user can swap
// two sensors' signals inside an array.

#include <cstddef>
#include <cstring>
#include <string>

#include "kernel/field.h"

namespace leme {

struct FieldLink {
    const Field* source = nullptr;
    Field* destination = nullptr;
    std::size_t sourceElement = 0;       // first element copied from the source
    std::size_t destinationElement = 0;  // first element written in the destination
    std::size_t count = 0;               // elements copied; 0 means the whole field
    bool wholeField() const { return count == 0; }

    // Copies what the source shows (its forced value where forced) into the destination's
    // memory, except the destination's forced elements, which keep their forced value.
    void transfer() const {
        if (wholeField() && !source->anyForced() && !destination->anyForced()) {
            std::memcpy(destination->data(), source->data(), source->byteSize());
            return;
        }
        const std::size_t size = elementSize(source->elementKind());
        const std::size_t n = wholeField() ? source->count() : count;
        for (std::size_t i = 0; i < n; ++i) {
            if (!destination->isForced(destinationElement + i)) {
                std::memcpy(destination->data() + (destinationElement + i) * size,
                            source->effectiveElement(sourceElement + i), size);
            }
        }
    }
    bool writes(std::size_t element) const {
        return wholeField() || element == destinationElement;
    }
    // "A.X -> B.Y" or "A.X[1] -> B.Y[0]", as scenario files and journals write it.
    std::string text() const {
        if (wholeField()) return source->path() + " -> " + destination->path();
        auto at = [](const Field* f, std::size_t e) {
            return f->count() > 1 ? f->path() + "[" + std::to_string(e) + "]" : f->path();
        };
        return at(source, sourceElement) + " -> " + at(destination, destinationElement);
    }
};

}  // namespace leme
