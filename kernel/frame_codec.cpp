#include "kernel/frame_codec.h"

#include <zlib.h>

#include <cstddef>
#include <cstring>

namespace leme {

namespace {

template <typename T>
void put(std::vector<std::byte>& out, T value) {
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    out.insert(out.end(), p, p + sizeof(T));
}

template <typename T>
T get(const std::byte*& p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    p += sizeof(T);
    return value;
}

// XOR with the previous frame, then transpose so byte k of every frame is contiguous.
std::vector<std::byte> pack(const std::vector<std::byte>& frames, std::size_t frameSize) {
    const std::size_t count = frames.size() / frameSize;
    std::vector<std::byte> out(frames.size());
    for (std::size_t f = 0; f < count; ++f) {
        for (std::size_t b = 0; b < frameSize; ++b) {
            std::byte v = frames[f * frameSize + b];
            if (f > 0) v ^= frames[(f - 1) * frameSize + b];
            out[b * count + f] = v;
        }
    }
    return out;
}

std::vector<std::byte> unpack(const std::vector<std::byte>& packed, std::size_t frameSize) {
    const std::size_t count = packed.size() / frameSize;
    std::vector<std::byte> frames(packed.size());
    for (std::size_t f = 0; f < count; ++f) {
        for (std::size_t b = 0; b < frameSize; ++b) {
            std::byte v = packed[b * count + f];
            if (f > 0) v ^= frames[(f - 1) * frameSize + b];
            frames[f * frameSize + b] = v;
        }
    }
    return frames;
}

}  // namespace

std::vector<std::byte> encodeChunk(const std::vector<std::byte>& frames, std::size_t frameSize) {
    const std::vector<std::byte> packed = pack(frames, frameSize);
    uLongf compressedSize = compressBound(static_cast<uLong>(packed.size()));
    std::vector<std::byte> compressed(compressedSize);
    compress2(reinterpret_cast<Bytef*>(compressed.data()), &compressedSize,
              reinterpret_cast<const Bytef*>(packed.data()), static_cast<uLong>(packed.size()), 6);
    compressed.resize(compressedSize);

    ChunkHeader h;
    h.frameCount = static_cast<std::uint32_t>(frames.size() / frameSize);
    std::memcpy(&h.firstTime, frames.data(), sizeof(Nanoseconds));
    std::memcpy(&h.lastTime, frames.data() + (h.frameCount - 1) * frameSize, sizeof(Nanoseconds));
    h.compressedSize = static_cast<std::uint32_t>(compressed.size());
    h.crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(compressed.data()), h.compressedSize));
    h.frameSize = static_cast<std::uint32_t>(frameSize);

    std::vector<std::byte> out;
    out.reserve(ChunkHeader::kSize + compressed.size());
    put(out, ChunkHeader::kMagic);
    put(out, h.frameCount);
    put(out, h.firstTime);
    put(out, h.lastTime);
    put(out, h.compressedSize);
    put(out, h.crc);
    put(out, h.frameSize);
    out.insert(out.end(), compressed.begin(), compressed.end());
    return out;
}

std::optional<ChunkHeader> readChunkHeader(const std::byte* data, std::size_t available) {
    if (available < ChunkHeader::kSize) return std::nullopt;
    const std::byte* p = data;
    if (get<std::uint32_t>(p) != ChunkHeader::kMagic) return std::nullopt;
    ChunkHeader h;
    h.frameCount = get<std::uint32_t>(p);
    h.firstTime = get<Nanoseconds>(p);
    h.lastTime = get<Nanoseconds>(p);
    h.compressedSize = get<std::uint32_t>(p);
    h.crc = get<std::uint32_t>(p);
    h.frameSize = get<std::uint32_t>(p);
    // The header is outside the CRC: bound what it may ask for (a chunk is a few MB at most).
    constexpr std::uint64_t kMaxChunkBytes = 1ULL << 28;
    if (h.frameCount == 0 || h.frameSize < sizeof(Nanoseconds) || h.lastTime < h.firstTime ||
        static_cast<std::uint64_t>(h.frameCount) * h.frameSize > kMaxChunkBytes ||
        h.compressedSize > kMaxChunkBytes) {
        return std::nullopt;
    }
    return h;
}

std::vector<std::byte> decodeChunk(const ChunkHeader& h, const std::byte* body) {
    if (crc32(0, reinterpret_cast<const Bytef*>(body), h.compressedSize) != h.crc) return {};
    std::vector<std::byte> packed(static_cast<std::size_t>(h.frameCount) * h.frameSize);
    uLongf size = static_cast<uLongf>(packed.size());
    if (uncompress(reinterpret_cast<Bytef*>(packed.data()), &size,
                   reinterpret_cast<const Bytef*>(body), h.compressedSize) != Z_OK ||
        size != packed.size()) {
        return {};
    }
    return unpack(packed, h.frameSize);
}

}  // namespace leme
