/* CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR.
 * Its standard check value, the CRC of the ASCII bytes "123456789", is 0x29B1. */
#ifndef LEME_OBC_CRC16_H
#define LEME_OBC_CRC16_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define OBC_CRC16_INIT 0xFFFFu

/* Continues a CRC over more bytes: start with OBC_CRC16_INIT. */
uint16_t obc_crc16_update(uint16_t crc, const uint8_t* data, size_t size);
uint16_t obc_crc16(const uint8_t* data, size_t size);

#ifdef __cplusplus
}
#endif

#endif
