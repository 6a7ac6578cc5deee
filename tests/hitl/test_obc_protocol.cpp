// The serial protocol of docs/obc-protocol.md: CRC, encoding, and the stream parser's handling of
// garbage, truncated and oversized frames. References: the CRC-16/CCITT-FALSE standard check
// value; the frame layout of the document (bytes computed by hand); identity on round trips.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "models/obc/link/obc_crc16.h"
#include "models/obc/link/obc_frame.h"
#include "models/obc/link/obc_parser.h"

namespace {

obc_frame sample(std::uint16_t sequence) {
    obc_frame f{};
    f.type = OBC_FRAME_SENSORS;
    f.sequence = sequence;
    f.time_ns = 1234567890123ULL;
    f.count = OBC_SENS_COUNT;
    for (int i = 0; i < OBC_SENS_COUNT; ++i) f.values[i] = 0.25f * static_cast<float>(i) - 1.0f;
    return f;
}

std::vector<std::uint8_t> encoded(const obc_frame& f) {
    std::vector<std::uint8_t> bytes(OBC_FRAME_MAX);
    bytes.resize(obc_frame_encode(&f, bytes.data(), bytes.size()));
    return bytes;
}

std::vector<obc_frame> parseAll(obc_parser& p, const std::vector<std::uint8_t>& bytes) {
    std::vector<obc_frame> frames;
    std::size_t at = 0;
    while (at < bytes.size()) {
        at += obc_parser_feed(&p, bytes.data() + at, bytes.size() - at);
        obc_frame f;
        while (obc_parser_next(&p, &f)) frames.push_back(f);
    }
    return frames;
}

}  // namespace

TEST(ObcProtocol, Crc16CcittFalseCheckValue) {
    // The catalogue check value of CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF): 0x29B1.
    const char* check = "123456789";
    EXPECT_EQ(obc_crc16(reinterpret_cast<const std::uint8_t*>(check), 9), 0x29B1);
    // Incremental use gives the same answer.
    std::uint16_t crc =
        obc_crc16_update(OBC_CRC16_INIT, reinterpret_cast<const std::uint8_t*>(check), 4);
    crc = obc_crc16_update(crc, reinterpret_cast<const std::uint8_t*>(check) + 4, 5);
    EXPECT_EQ(crc, 0x29B1);
}

TEST(ObcProtocol, LayoutIsLittleEndianAsDocumented) {
    obc_frame f{};
    f.type = OBC_FRAME_COMMANDS;
    f.sequence = 0x0102;
    f.time_ns = 0x0807060504030201ULL;
    f.count = 1;
    f.values[0] = 1.0f;  // IEEE 754: 0x3F800000
    const auto b = encoded(f);
    ASSERT_EQ(b.size(), 14U + 4U + 2U);
    const std::vector<std::uint8_t> head = {0xEB, 0x90, 0x02, 0x02, 0x01, 0x04, 0x01, 0x02, 0x03,
                                            0x04, 0x05, 0x06, 0x07, 0x08, 0x00, 0x00, 0x80, 0x3F};
    EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + 18), head);
    const std::uint16_t crc = obc_crc16(b.data() + 2, 16);
    EXPECT_EQ(b[18], crc & 0xFF);
    EXPECT_EQ(b[19], crc >> 8);
}

TEST(ObcProtocol, EncodeDecodeRoundTrip) {
    const obc_frame f = sample(65535);
    obc_parser p;
    obc_parser_init(&p);
    const auto frames = parseAll(p, encoded(f));
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].type, f.type);
    EXPECT_EQ(frames[0].sequence, 65535);
    EXPECT_EQ(frames[0].time_ns, f.time_ns);
    ASSERT_EQ(frames[0].count, f.count);
    EXPECT_EQ(std::memcmp(frames[0].values, f.values, 4U * f.count), 0);
    EXPECT_EQ(obc_parser_bad_frames(&p.stats), 0U);
}

TEST(ObcProtocol, ResynchronisesAfterGarbage) {
    obc_parser p;
    obc_parser_init(&p);
    // Garbage that includes lone sync bytes and a false sync pair with an absurd length.
    std::vector<std::uint8_t> stream = {0x00, 0xEB, 0x11, 0x90, 0xEB, 0x90, 0x01, 0, 0, 0xFF, 7};
    const std::size_t garbage = stream.size();
    for (std::uint16_t s = 0; s < 3; ++s) {
        const auto b = encoded(sample(s));
        stream.insert(stream.end(), b.begin(), b.end());
        stream.push_back(0x55);  // one random byte between frames
    }
    const auto frames = parseAll(p, stream);
    ASSERT_EQ(frames.size(), 3U);
    for (std::uint16_t s = 0; s < 3; ++s) EXPECT_EQ(frames[s].sequence, s);
    EXPECT_EQ(p.stats.oversized, 1U);  // the false pair's length 0xFF
    EXPECT_EQ(p.stats.frames, 3U);
    // Every byte that is not in a frame is accounted for: garbage + the 3 separators, less the
    // false pair's sync0 that was counted as an oversized frame instead.
    EXPECT_EQ(p.stats.garbage_bytes + 1U, garbage + 3U);
}

TEST(ObcProtocol, TruncatedFrameIsDroppedAndTheNextOneKept) {
    obc_parser p;
    obc_parser_init(&p);
    auto cut = encoded(sample(1));
    cut.resize(cut.size() / 2);
    auto whole = encoded(sample(2));
    std::vector<std::uint8_t> stream = cut;
    stream.insert(stream.end(), whole.begin(), whole.end());
    const auto frames = parseAll(p, stream);
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].sequence, 2);
    EXPECT_EQ(p.stats.crc_errors, 1U);  // the cut frame ran into the next: its CRC fails
    EXPECT_EQ(obc_parser_bad_frames(&p.stats), 1U);

    // A frame cut short before a quiet line is dropped when the line goes idle.
    parseAll(p, cut);
    obc_parser_idle(&p);
    EXPECT_EQ(p.stats.truncated, 1U);
    EXPECT_EQ(obc_parser_bad_frames(&p.stats), 2U);
    EXPECT_EQ(parseAll(p, whole).size(), 1U);
}

TEST(ObcProtocol, CorruptedAndOversizedFramesAreCounted) {
    obc_parser p;
    obc_parser_init(&p);
    auto bad = encoded(sample(1));
    bad[20] ^= 0x40;  // one payload bit flipped
    auto big = encoded(sample(2));
    big[5] = OBC_MAX_PAYLOAD + 4;  // a length over the maximum
    auto odd = encoded(sample(3));
    odd[2] = 0x7F;  // an unknown type
    std::vector<std::uint8_t> stream = bad;
    stream.insert(stream.end(), big.begin(), big.end());
    stream.insert(stream.end(), odd.begin(), odd.end());
    const auto good = encoded(sample(4));
    stream.insert(stream.end(), good.begin(), good.end());
    const auto frames = parseAll(p, stream);
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].sequence, 4);
    EXPECT_EQ(p.stats.crc_errors, 1U);
    EXPECT_EQ(p.stats.oversized, 1U);
    EXPECT_EQ(p.stats.unknown_type, 1U);
    EXPECT_EQ(obc_parser_bad_frames(&p.stats), 3U);
}

TEST(ObcProtocol, EncoderRefusesWhatDoesNotFit) {
    obc_frame f = sample(0);
    std::uint8_t small[10];
    EXPECT_EQ(obc_frame_encode(&f, small, sizeof small), 0U);
    f.count = OBC_MAX_VALUES + 1;
    std::uint8_t room[2 * OBC_FRAME_MAX];
    EXPECT_EQ(obc_frame_encode(&f, room, sizeof room), 0U);
}
