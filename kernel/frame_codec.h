#pragma once
// The recorded frames of a session, packed in chunks: a frame is the simulation time and the bytes
// of every recorded field; a chunk is a run of frames, each XORed with the one before and then
// byte-transposed (slowly changing doubles leave long runs of equal bytes), compressed with zlib,
// framed by a header with a CRC so a torn write at the end of a file is recognised and dropped.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kernel/sim_time.h"

namespace leme {

struct ChunkHeader {
    static constexpr std::uint32_t kMagic = 0x4b434d4c;  // "LMCK"
    static constexpr std::size_t kSize = 4 + 4 + 8 + 8 + 4 + 4 + 4;
    std::uint32_t frameCount = 0;
    Nanoseconds firstTime = 0;
    Nanoseconds lastTime = 0;
    std::uint32_t compressedSize = 0;
    std::uint32_t crc = 0;
    std::uint32_t frameSize = 0;  // bytes per frame, the time included
};

// `frames` holds frameCount frames of frameSize bytes, each starting with its int64 time.
std::vector<std::byte> encodeChunk(const std::vector<std::byte>& frames, std::size_t frameSize);
// Reads a header at `data`; nullopt if it is not a complete, intact header.
std::optional<ChunkHeader> readChunkHeader(const std::byte* data, std::size_t available);
// Decodes the body that follows a header (checks the CRC). Empty on corruption.
std::vector<std::byte> decodeChunk(const ChunkHeader& header, const std::byte* body);

}  // namespace leme
