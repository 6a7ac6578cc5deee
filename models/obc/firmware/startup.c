/* Reset and the vector table for the Cortex-M4F: zero .bss, give the FPU access, run main. No
 * interrupt is used; every exception stops in a loop a debugger can find. */
#include <stdint.h>

extern uint32_t __bss_start, __bss_end, __stack_top;
int main(void);
void reset_handler(void);
void default_handler(void);

#define SCB_CPACR (*(volatile uint32_t*)0xE000ED88u)

void reset_handler(void) {
    for (uint32_t* p = &__bss_start; p < &__bss_end; ++p) *p = 0;
    /* CP10 and CP11 full access: the FPU, before any float instruction */
    SCB_CPACR |= (0xFu << 20);
    __asm volatile("dsb\n\tisb");
    main();
    for (;;) {
    }
}

void default_handler(void) {
    for (;;) {
    }
}

typedef void (*vector)(void);

__attribute__((section(".vectors"), used)) static const vector vectors[16] = {
    (vector)(uintptr_t)&__stack_top, /* initial stack pointer */
    reset_handler,
    default_handler, /* NMI */
    default_handler, /* HardFault */
    default_handler, /* MemManage */
    default_handler, /* BusFault */
    default_handler, /* UsageFault */
    0,
    0,
    0,
    0,
    default_handler, /* SVCall */
    default_handler, /* DebugMon */
    0,
    default_handler, /* PendSV */
    default_handler, /* SysTick: polled, see systick.h */
};
