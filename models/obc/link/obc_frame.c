#include "obc_frame.h"

#include <string.h>

#include "obc_crc16.h"

static void put_u16(uint8_t* p, uint16_t v) {
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)(v >> 8);
}

static uint16_t get_u16(const uint8_t* p) { return (uint16_t)(p[0] | (uint16_t)(p[1] << 8)); }

static void put_u32(uint8_t* p, uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = (uint8_t)(v >> (8 * i));
}

static uint32_t get_u32(const uint8_t* p) {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= (uint32_t)p[i] << (8 * i);
    return v;
}

size_t obc_frame_encode(const obc_frame* frame, uint8_t* out, size_t capacity) {
    if (frame->count > OBC_MAX_VALUES) return 0;
    const size_t payload = 4u * frame->count;
    const size_t size = OBC_HEADER_SIZE + payload + OBC_CRC_SIZE;
    if (size > capacity) return 0;
    out[0] = OBC_SYNC0;
    out[1] = OBC_SYNC1;
    out[2] = frame->type;
    put_u16(out + 3, frame->sequence);
    out[5] = (uint8_t)payload;
    put_u32(out + 6, (uint32_t)(frame->time_ns & 0xFFFFFFFFu));
    put_u32(out + 10, (uint32_t)(frame->time_ns >> 32));
    for (size_t i = 0; i < frame->count; ++i) {
        uint32_t bits;
        memcpy(&bits, &frame->values[i], sizeof bits); /* the IEEE 754 bit pattern */
        put_u32(out + OBC_HEADER_SIZE + 4u * i, bits);
    }
    put_u16(out + OBC_HEADER_SIZE + payload, obc_crc16(out + 2, OBC_HEADER_SIZE - 2 + payload));
    return size;
}

void obc_frame_decode(const uint8_t* bytes, obc_frame* frame) {
    frame->type = bytes[2];
    frame->sequence = get_u16(bytes + 3);
    frame->count = (uint8_t)(bytes[5] / 4u);
    frame->time_ns = (uint64_t)get_u32(bytes + 6) | ((uint64_t)get_u32(bytes + 10) << 32);
    for (size_t i = 0; i < frame->count; ++i) {
        const uint32_t bits = get_u32(bytes + OBC_HEADER_SIZE + 4u * i);
        memcpy(&frame->values[i], &bits, sizeof bits);
    }
}
