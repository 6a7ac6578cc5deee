// A session's frame chunks (the recorded frames on disk): a torn or corrupted chunk is
// recognised by its header or CRC, never read past its end.
#include "kernel/frame_codec.h"
#include "tests/fuzz/fuzz_input.h"

using namespace leme;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto* bytes = reinterpret_cast<const std::byte*>(data);
    const std::optional<ChunkHeader> header = readChunkHeader(bytes, size);
    if (!header) return 0;
    if (header->compressedSize > size - ChunkHeader::kSize) return 0;
    (void)decodeChunk(*header, bytes + ChunkHeader::kSize);
    return 0;
}
