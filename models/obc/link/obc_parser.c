#include "obc_parser.h"

#include <string.h>

#include "obc_crc16.h"

static void drop(obc_parser* parser, size_t count) {
    memmove(parser->buffer, parser->buffer + count, parser->size - count);
    parser->size -= count;
}

void obc_parser_init(obc_parser* parser) { memset(parser, 0, sizeof *parser); }

size_t obc_parser_feed(obc_parser* parser, const uint8_t* data, size_t size) {
    const size_t room = sizeof parser->buffer - parser->size;
    const size_t taken = size < room ? size : room;
    memcpy(parser->buffer + parser->size, data, taken);
    parser->size += taken;
    return taken;
}

static int known_type(uint8_t type) {
    return type == OBC_FRAME_SENSORS || type == OBC_FRAME_COMMANDS || type == OBC_FRAME_NAVIGATION;
}

int obc_parser_next(obc_parser* parser, obc_frame* frame) {
    for (;;) {
        size_t skipped = 0;
        while (skipped < parser->size && parser->buffer[skipped] != OBC_SYNC0) ++skipped;
        parser->stats.garbage_bytes += (uint32_t)skipped;
        drop(parser, skipped);
        if (parser->size < 2) return 0;
        if (parser->buffer[1] != OBC_SYNC1) {
            parser->stats.garbage_bytes += 1;
            drop(parser, 1);
            continue;
        }
        if (parser->size < OBC_HEADER_SIZE) return 0;
        const uint8_t length = parser->buffer[5];
        if (length > OBC_MAX_PAYLOAD || length % 4u != 0) {
            parser->stats.oversized += 1;
            drop(parser, 1);
            continue;
        }
        if (!known_type(parser->buffer[2])) {
            parser->stats.unknown_type += 1;
            drop(parser, 1);
            continue;
        }
        const size_t total = OBC_HEADER_SIZE + length + OBC_CRC_SIZE;
        if (parser->size < total) return 0;
        const uint16_t expected = obc_crc16(parser->buffer + 2, OBC_HEADER_SIZE - 2 + length);
        const uint16_t got =
            (uint16_t)(parser->buffer[total - 2] | (uint16_t)(parser->buffer[total - 1] << 8));
        if (expected != got) {
            parser->stats.crc_errors += 1;
            drop(parser, 1);
            continue;
        }
        obc_frame_decode(parser->buffer, frame);
        parser->stats.frames += 1;
        drop(parser, total);
        return 1;
    }
}

void obc_parser_idle(obc_parser* parser) {
    if (parser->size == 0) return;
    if (parser->buffer[0] == OBC_SYNC0) {
        parser->stats.truncated += 1;
    } else {
        parser->stats.garbage_bytes += (uint32_t)parser->size;
    }
    parser->size = 0;
}

uint32_t obc_parser_bad_frames(const obc_parser_stats* stats) {
    return stats->crc_errors + stats->oversized + stats->unknown_type + stats->truncated;
}
