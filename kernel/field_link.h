#pragma once
// A dataflow link from an output field to an input field of the same type and size.

#include <cstring>

#include "kernel/field.h"

namespace leme {

struct FieldLink {
    const Field* source = nullptr;
    Field* destination = nullptr;

    // Copies what the source shows (its forced value where forced) into the destination's
    // memory, except the destination's forced elements, which keep their forced value.
    void transfer() const {
        if (!source->anyForced() && !destination->anyForced()) {
            std::memcpy(destination->data(), source->data(), source->byteSize());
            return;
        }
        const std::size_t size = elementSize(source->elementKind());
        for (std::size_t i = 0; i < source->count(); ++i) {
            if (!destination->isForced(i)) {
                std::memcpy(destination->data() + i * size, source->effectiveElement(i), size);
            }
        }
    }
};

}  // namespace leme
