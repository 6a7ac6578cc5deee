#pragma once
// Snapshot files: a header (magic, format version, scenario identity, simulation time, payload
// size, CRC-32 of the payload) then the simulator's state. Written to a temporary file and renamed
// into place, so a crash never leaves half a snapshot under the real name. A file from another
// scenario, a newer format, or with a bad checksum is refused and the simulation is untouched.

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/atomic_file.h"  // writeFileAtomically, which snapshots and sessions use
#include "kernel/result.h"
#include "kernel/sim_time.h"

namespace leme {

class Simulator;

inline constexpr std::uint32_t kSnapshotFormatVersion = 2;  // 2: links are part of the state

struct SnapshotInfo {
    std::uint32_t formatVersion = 0;
    std::uint64_t identity = 0;
    Nanoseconds simulationTime = 0;
};

// The complete snapshot, header included, in memory (sessions keep keyframes like this).
std::vector<std::byte> encodeSnapshot(const Simulator& simulator);
// Checks and restores; `source` names the data in messages (a file name).
Result restoreSnapshot(Simulator& simulator, const std::vector<std::byte>& snapshot,
                       const std::string& source);
Result readSnapshotInfo(const std::vector<std::byte>& snapshot, const std::string& source,
                        SnapshotInfo& info);

Result readWholeFile(const std::string& path, std::vector<std::byte>& bytes);

Result storeSnapshotFile(Simulator& simulator, const std::string& path);
Result restoreSnapshotFile(Simulator& simulator, const std::string& path);

}  // namespace leme
