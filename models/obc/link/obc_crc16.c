#include "obc_crc16.h"

/* Bitwise rather than table-driven: a frame is under 100 bytes and the firmware stays small. */
uint16_t obc_crc16_update(uint16_t crc, const uint8_t* data, size_t size) {
    for (size_t i = 0; i < size; ++i) {
        crc = (uint16_t)(crc ^ (uint16_t)(data[i] << 8));
        for (int bit = 0; bit < 8; ++bit) {
            /* Shifted first, then chosen: the same bits, and GCC's -fsanitize=undefined (which
               instruments the shift) sees no int narrowed inside the conditional (-Wconversion). */
            const uint16_t shifted = (uint16_t)(crc << 1);
            crc = (crc & 0x8000u) ? (uint16_t)(shifted ^ 0x1021u) : shifted;
        }
    }
    return crc;
}

uint16_t obc_crc16(const uint8_t* data, size_t size) {
    return obc_crc16_update(OBC_CRC16_INIT, data, size);
}
