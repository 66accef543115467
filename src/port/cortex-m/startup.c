/* Minimal Cortex-M startup for QEMU mps2 boards (no C library start files): vector table, FPU
 * enable, .data copy, .bss clear, stack painting, main(), semihosting exit. Every fault ends the
 * run with exit status 1 so that a crashed target never hangs (recipe: feasibility.md s2.3). */
#include <stdint.h>
#include "topspin/port.h"

extern uint32_t __stack_top, __stack_limit, __data_load, __data_start, __data_end, __bss_start__,
    __bss_end__;
int main(void);
void Reset_Handler(void);
void Fault_Handler(void);

#define STACK_PAINT 0xA5A5A5A5u

void Fault_Handler(void)
{
    tsp_puts("FAULT\n");
    tsp_exit(1);
}

static void paint_stack(void)
{
    /* paint from the stack limit up to 64 bytes below the current stack pointer */
    uint32_t sp;
    __asm volatile("mov %0, sp" : "=r"(sp));
    for (uint32_t *p = &__stack_limit; (uint32_t)p < sp - 64u; p++)
        *p = STACK_PAINT;
}

uint32_t tsp_stack_used_bytes(void)
{
    const uint32_t *p = &__stack_limit;
    while (p < &__stack_top && *p == STACK_PAINT)
        p++;
    return (uint32_t)((uintptr_t)&__stack_top - (uintptr_t)p);
}

void Reset_Handler(void)
{
#if defined(__ARM_FP)
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20; /* CPACR: CP10+CP11 full access */
    __asm volatile("dsb\n isb");
#endif
    for (uint32_t *s = &__data_load, *d = &__data_start; d < &__data_end;)
        *d++ = *s++;
    for (uint32_t *d = &__bss_start__; d < &__bss_end__;)
        *d++ = 0u;
    paint_stack();
    tsp_exit(main());
}

__attribute__((section(".vectors"), used)) void (*const ts_vector_table[16])(void) = {
    (void (*)(void))(uintptr_t)&__stack_top,
    Reset_Handler,
    Fault_Handler, /* NMI */
    Fault_Handler, /* HardFault */
    Fault_Handler, /* MemManage */
    Fault_Handler, /* BusFault */
    Fault_Handler, /* UsageFault */
    0,
    0,
    0,
    0,
    Fault_Handler, /* SVC */
    Fault_Handler, /* DebugMon */
    0,
    Fault_Handler, /* PendSV */
    Fault_Handler, /* SysTick (never enabled with interrupt) */
};
