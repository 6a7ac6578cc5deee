// The serial line from an on-board computer: any bytes, in any pieces, give frames or counted
// errors (models/obc/link/obc_parser.c).
#include <algorithm>

#include "models/obc/link/obc_parser.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    obc_parser parser;
    obc_parser_init(&parser);
    // The first byte says how the line cuts the rest into reads.
    const std::size_t piece = size ? 1 + data[0] % 64 : 1;
    for (std::size_t at = size ? 1 : 0; at < size;) {
        const std::size_t n = std::min(piece, size - at);
        at += obc_parser_feed(&parser, data + at, n);
        obc_frame frame;
        while (obc_parser_next(&parser, &frame)) {
        }
        if (n == 0) break;
    }
    obc_parser_idle(&parser);
    (void)obc_parser_bad_frames(&parser.stats);
    return 0;
}
