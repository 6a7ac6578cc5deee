#pragma once
// A copy of everything the GUI shows about the running simulation at one instant: the time, the
// counters, and the effective value and forcing of every published field. Taken on the simulation
// thread (field values must only be read there) and handed to the GUI thread latest-wins.

#include <QString>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/sim_time.h"

namespace leme {
class Field;
class Simulator;
}  // namespace leme

namespace leme::views {

struct SimulationFrame {
    std::uint64_t serial = 0;  // increases with every capture, so a reader sees what is new
    Nanoseconds simulationTime = 0;
    std::uint64_t instants = 0;
    std::uint64_t overruns = 0;
    std::uint64_t linksRevision = 0;  // Simulator::linksRevision(): the wiring changed
    std::vector<std::byte> values;      // every field's effective elements, packed
    std::vector<unsigned char> forced;  // one flag per element, packed
};

// Where each field's elements live inside a frame; built once per scenario (metadata is fixed).
class FrameLayout {
  public:
    FrameLayout() = default;
    explicit FrameLayout(const std::vector<Field*>& fields);

    // On the simulation thread: copies the values of every field into `frame`.
    void capture(const Simulator& simulator, SimulationFrame& frame) const;

    std::size_t fieldCount() const { return fields_.size(); }
    const Field& field(std::size_t index) const { return *fields_[index]; }
    bool holds(const SimulationFrame& frame) const {
        return frame.values.size() == valueBytes_ && frame.forced.size() == elementCount_;
    }
    // The text of one element ("true", "3", "0.25", an enum name) or of the whole field.
    QString elementText(const SimulationFrame& frame, std::size_t fieldIndex,
                        std::size_t element) const;
    QString valueText(const SimulationFrame& frame, std::size_t fieldIndex) const;
    double elementAsDouble(const SimulationFrame& frame, std::size_t fieldIndex,
                           std::size_t element) const;
    bool isForced(const SimulationFrame& frame, std::size_t fieldIndex, std::size_t element) const;
    bool anyForced(const SimulationFrame& frame, std::size_t fieldIndex) const;

  private:
    const std::byte* elementBytes(const SimulationFrame& frame, std::size_t fieldIndex,
                                  std::size_t element) const;

    std::vector<const Field*> fields_;
    std::vector<std::size_t> byteOffsets_;
    std::vector<std::size_t> elementOffsets_;
    std::size_t valueBytes_ = 0;
    std::size_t elementCount_ = 0;
};

}  // namespace leme::views
