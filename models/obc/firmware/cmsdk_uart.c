#include "cmsdk_uart.h"

#define UART0_BASE 0x40004000u
#define UART_DATA (*(volatile uint32_t*)(UART0_BASE + 0x000u))
#define UART_STATE (*(volatile uint32_t*)(UART0_BASE + 0x004u))
#define UART_CTRL (*(volatile uint32_t*)(UART0_BASE + 0x008u))
#define UART_BAUDDIV (*(volatile uint32_t*)(UART0_BASE + 0x010u))

#define STATE_TX_FULL 0x1u
#define STATE_RX_FULL 0x2u
#define CTRL_TX_EN 0x1u
#define CTRL_RX_EN 0x2u

void uart_init(uint32_t pclk_hz, uint32_t baud) {
    UART_BAUDDIV = pclk_hz / baud; /* the CMSDK UART requires at least 16 */
    UART_CTRL = CTRL_TX_EN | CTRL_RX_EN;
}

int uart_read(uint8_t* byte) {
    if ((UART_STATE & STATE_RX_FULL) == 0) return 0;
    *byte = (uint8_t)(UART_DATA & 0xFFu);
    return 1;
}

void uart_write(const uint8_t* data, size_t size) {
    for (size_t i = 0; i < size; ++i) {
        while (UART_STATE & STATE_TX_FULL) {
        }
        UART_DATA = data[i];
    }
}
