#pragma once
// A frame for remote clients: the values of the fields some client subscribed to, taken on the
// simulation thread between instants (field values must only be read there) and handed to the
// server's thread whole. Only the union of the subscriptions is read, not every field.

#include <QHash>
#include <QJsonValue>
#include <QSet>
#include <cstdint>
#include <vector>

#include "kernel/sim_time.h"
#include "kernel/simulator.h"

namespace leme::remote {

struct RemoteFrame {
    std::uint64_t serial = 0;  // increases with every capture
    Nanoseconds simulationTime = 0;
    SimulatorState state = SimulatorState::Building;
    std::uint64_t instants = 0;
    QHash<int, QJsonValue> values;  // by field index (Simulator::fields())
    QSet<int> forced;               // indices of fields with any element forced
};

// On the simulation thread.
void captureFrame(const Simulator& simulator, const std::vector<int>& fieldIndices,
                  RemoteFrame& frame);

}  // namespace leme::remote
