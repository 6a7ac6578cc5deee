/* The OBC's own clock from the Cortex-M SysTick timer, free-running at the processor clock over
 * its full 24 bits and read by polling: the elapsed time comes from the counter itself, so no
 * tick is lost when interrupts are late (QEMU drops periodic timer interrupts under host load;
 * a 1 kHz tick interrupt ran 30 % slow there). Call systick_ms at least every 0.6 s. */
#ifndef LEME_FW_SYSTICK_H
#define LEME_FW_SYSTICK_H

#include <stdint.h>

/* cpu_hz: the processor clock SysTick counts (25 MHz on the MPS2 FPGA images). */
void systick_start(uint32_t cpu_hz);
uint32_t systick_ms(void); /* milliseconds since systick_start, wraps after 49 days */

#endif
