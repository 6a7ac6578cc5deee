#include "remote/frame_capture.h"

#include "kernel/field.h"
#include "remote/json_values.h"

namespace leme::remote {

void captureFrame(const Simulator& simulator, const std::vector<int>& fieldIndices,
                  RemoteFrame& frame) {
    frame.simulationTime = simulator.simulationTime();
    frame.state = simulator.state();
    frame.instants = simulator.instantsExecuted();
    frame.values.clear();
    frame.forced.clear();
    const auto& fields = simulator.fields();
    for (int index : fieldIndices) {
        const Field& field = *fields[static_cast<std::size_t>(index)];
        frame.values.insert(index, fieldValueJson(field));
        if (field.anyForced()) frame.forced.insert(index);
    }
}

}  // namespace leme::remote
