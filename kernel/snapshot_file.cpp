#include "kernel/snapshot_file.h"

#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <fstream>

#include "kernel/simulator.h"

namespace leme {

namespace {

constexpr char kMagic[8] = {'L', 'E', 'M', 'E', 'S', 'N', 'A', 'P'};
constexpr std::size_t kHeaderSize = 8 + 4 + 8 + 8 + 8 + 4;

std::uint32_t crcOf(const std::byte* data, std::size_t size) {
    uLong crc = crc32(0L, Z_NULL, 0);
    // zlib takes uInt lengths; feed large payloads in pieces.
    while (size > 0) {
        const auto piece = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
        crc = crc32(crc, reinterpret_cast<const Bytef*>(data), piece);
        data += piece;
        size -= piece;
    }
    return static_cast<std::uint32_t>(crc);
}

std::string hex(std::uint64_t value) {
    char buffer[20];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
    return buffer;
}

}  // namespace

std::vector<std::byte> encodeSnapshot(const Simulator& simulator) {
    StateWriter payload;
    simulator.storeState(payload);
    StateWriter file;
    for (char c : kMagic) file.write(c);
    file.write(kSnapshotFormatVersion);
    file.write(simulator.identity());
    file.write(simulator.simulationTime());
    file.write<std::uint64_t>(payload.bytes().size());
    file.write(crcOf(payload.bytes().data(), payload.bytes().size()));
    std::vector<std::byte> bytes = file.bytes();
    bytes.insert(bytes.end(), payload.bytes().begin(), payload.bytes().end());
    return bytes;
}

Result readSnapshotInfo(const std::vector<std::byte>& snapshot, const std::string& source,
                        SnapshotInfo& info) {
    if (snapshot.size() < kHeaderSize || std::memcmp(snapshot.data(), kMagic, 8) != 0) {
        return Result::failure(source + ": not a Leme snapshot");
    }
    StateReader header(snapshot.data() + 8, kHeaderSize - 8);
    info.formatVersion = header.read<std::uint32_t>();
    info.identity = header.read<std::uint64_t>();
    info.simulationTime = header.read<Nanoseconds>();
    const auto payloadSize = header.read<std::uint64_t>();
    const auto crc = header.read<std::uint32_t>();
    if (info.formatVersion > kSnapshotFormatVersion) {
        return Result::failure(source + ": snapshot format " + std::to_string(info.formatVersion) +
                               " is newer than this Leme reads (" +
                               std::to_string(kSnapshotFormatVersion) + ")");
    }
    if (info.formatVersion < kSnapshotFormatVersion) {
        return Result::failure(source + ": snapshot format " + std::to_string(info.formatVersion) +
                               " is older than this Leme reads (" +
                               std::to_string(kSnapshotFormatVersion) +
                               ": links are part of the state); take the snapshot again");
    }
    if (snapshot.size() - kHeaderSize != payloadSize) {
        return Result::failure(source + ": snapshot is truncated or has extra bytes (" +
                               std::to_string(snapshot.size() - kHeaderSize) + " of " +
                               std::to_string(payloadSize) + " payload bytes)");
    }
    if (crcOf(snapshot.data() + kHeaderSize, payloadSize) != crc) {
        return Result::failure(source +
                               ": snapshot checksum does not match (the file is corrupted)");
    }
    return Result::success();
}

Result restoreSnapshot(Simulator& simulator, const std::vector<std::byte>& snapshot,
                       const std::string& source) {
    SnapshotInfo info;
    if (Result r = readSnapshotInfo(snapshot, source, info); !r) return r;
    if (info.identity != simulator.identity()) {
        return Result::failure(source + ": snapshot of another scenario (identity " +
                               hex(info.identity) + ", this scenario " + hex(simulator.identity()) +
                               ")");
    }
    Result r = simulator.restoreState(snapshot.data() + kHeaderSize, snapshot.size() - kHeaderSize);
    if (!r) return Result::failure(source + ": " + r.message);
    simulator.logger().event(
        "Snapshot", "restored " + source + " at t=" + formatSeconds(info.simulationTime) + " s");
    return Result::success();
}

Result readWholeFile(const std::string& path, std::vector<std::byte>& bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Result::failure(path + ": cannot open");
    in.seekg(0, std::ios::end);
    bytes.resize(static_cast<std::size_t>(in.tellg()));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!in) return Result::failure(path + ": read failed");
    return Result::success();
}

Result storeSnapshotFile(Simulator& simulator, const std::string& path) {
    const std::vector<std::byte> bytes = encodeSnapshot(simulator);
    if (Result r = writeFileAtomically(path, bytes); !r) return r;
    simulator.logger().event(
        "Snapshot", "stored " + path + " at t=" + formatSeconds(simulator.simulationTime()) + " s");
    return Result::success();
}

Result restoreSnapshotFile(Simulator& simulator, const std::string& path) {
    std::vector<std::byte> bytes;
    if (Result r = readWholeFile(path, bytes); !r) return r;
    return restoreSnapshot(simulator, bytes, path);
}

}  // namespace leme
