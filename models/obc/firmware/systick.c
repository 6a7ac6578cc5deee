#include "systick.h"

#define SYST_CSR (*(volatile uint32_t*)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t*)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t*)0xE000E018u)
#define SYST_MASK 0x00FFFFFFu

static uint32_t g_cycles_per_ms;
static uint32_t g_last;   /* counter value at the previous read (it counts down) */
static uint64_t g_cycles; /* processor cycles since start */

void systick_start(uint32_t cpu_hz) {
    g_cycles_per_ms = cpu_hz / 1000u;
    SYST_RVR = SYST_MASK;
    SYST_CVR = 0;
    SYST_CSR = 0x5u; /* enable, processor clock, no interrupt */
    g_last = SYST_CVR & SYST_MASK;
    g_cycles = 0;
}

uint32_t systick_ms(void) {
    const uint32_t now = SYST_CVR & SYST_MASK;
    g_cycles += (g_last - now) & SYST_MASK; /* down-counter, modulo 2^24 */
    g_last = now;
    return (uint32_t)(g_cycles / g_cycles_per_ms);
}
