/* The OBC firmware: the flight core and the protocol of leme-obc (obc_app.c), on bare metal. The
 * main loop reads every received byte and, when SysTick says the cycle is due, runs one control
 * cycle and writes its command frame. */
#include <stdint.h>

#include "cmsdk_uart.h"
#include "models/obc/computer/obc_app.h"
#include "systick.h"

#ifndef OBC_CYCLE_MS
#define OBC_CYCLE_MS 1000u /* the thesis's 1 Hz */
#endif
#define CPU_HZ 25000000u /* MPS2 FPGA images: 25 MHz processor and APB clocks */
#define BAUD 115200u

static obc_app g_app;

int main(void) {
    obc_app_init(&g_app);
    uart_init(CPU_HZ, BAUD);
    systick_start(CPU_HZ);
    uint32_t next = OBC_CYCLE_MS;
    for (;;) {
        uint8_t byte;
        while (uart_read(&byte)) obc_app_receive(&g_app, &byte, 1);
        if ((int32_t)(systick_ms() - next) >= 0) {
            uint8_t frame[OBC_FRAME_MAX];
            const size_t size = obc_app_cycle(&g_app, frame, sizeof frame);
            if (size > 0) uart_write(frame, size);
            next += OBC_CYCLE_MS;
        }
    }
}
