/* Finds frames in a byte stream that may hold garbage, cut frames and corrupted bytes.
 *
 * Bytes go in with obc_parser_feed and frames come out with obc_parser_next. Anything that is not
 * a valid frame is dropped one byte at a time, so the parser resynchronises on the next sync
 * pair, even one inside a frame it just rejected (a truncated frame followed by a good one costs
 * only the truncated one). Every rejection is counted. */
#ifndef LEME_OBC_PARSER_H
#define LEME_OBC_PARSER_H

#include <stddef.h>
#include <stdint.h>

#include "obc_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    uint32_t frames;        /* valid frames delivered */
    uint32_t crc_errors;    /* complete length, wrong CRC (also a frame cut short by the next) */
    uint32_t oversized;     /* length byte over OBC_MAX_PAYLOAD or not a multiple of 4 */
    uint32_t unknown_type;  /* valid sync, unknown type byte */
    uint32_t truncated;     /* a frame left incomplete when the line went idle */
    uint32_t garbage_bytes; /* bytes skipped outside any frame */
} obc_parser_stats;

typedef struct {
    uint8_t buffer[2u * OBC_FRAME_MAX];
    size_t size;
    obc_parser_stats stats;
} obc_parser;

void obc_parser_init(obc_parser* parser);
/* Takes as many bytes as there is room for; returns how many it took. Call obc_parser_next
 * until it returns 0 to make room. */
size_t obc_parser_feed(obc_parser* parser, const uint8_t* data, size_t size);
/* 1 and the frame when a valid one is complete, else 0. */
int obc_parser_next(obc_parser* parser, obc_frame* frame);
/* The line went quiet: a partial frame will never complete, so it is dropped and counted. */
void obc_parser_idle(obc_parser* parser);
/* Frames rejected for any reason (the BadFrames statistic). */
uint32_t obc_parser_bad_frames(const obc_parser_stats* stats);

#ifdef __cplusplus
}
#endif

#endif
