/* The Arm CMSDK APB UART (UART0 of the MPS2 images at 0x40004000), polled: the OBC reads a byte
 * whenever one is there and writes its one command frame a cycle. */
#ifndef LEME_FW_CMSDK_UART_H
#define LEME_FW_CMSDK_UART_H

#include <stddef.h>
#include <stdint.h>

void uart_init(uint32_t pclk_hz, uint32_t baud);
int uart_read(uint8_t* byte); /* 1 and the byte when one was received, else 0 */
void uart_write(const uint8_t* data, size_t size);

#endif
