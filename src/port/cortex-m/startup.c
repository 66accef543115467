/* Minimal Cortex-M startup for QEMU mps2 boards (no C library start files): vector table, FPU
 * enable, .data copy, .bss clear, stack painting, main(), semihosting exit. Every fault ends the
 * run with exit status 1 so that a crashed target never hangs (recipe: feasibility.md s2.3). */
#include <stdint.h>
#include "topspin/port.h"

/* linker-script symbols: only their addresses are meaningful */
extern uint32_t __stack_top[], __stack_limit[], __data_load[], __data_start[], __data_end[],
    __bss_start__[], __bss_end__[];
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
    uint32_t *p = __stack_limit;
    for (uint32_t n = (sp - 64u - (uint32_t)(uintptr_t)p) / 4u; n > 0u; n--) {
        *p++ = STACK_PAINT;
    }
}

uint32_t tsp_stack_used_bytes(void)
{
    const uint32_t words = (uint32_t)((uintptr_t)__stack_top - (uintptr_t)__stack_limit) / 4u;
    uint32_t i = 0;
    while (i < words && __stack_limit[i] == STACK_PAINT) {
        i++;
    }
    return (words - i) * 4u;
}

void Reset_Handler(void)
{
#if defined(__ARM_FP)
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20; /* CPACR: CP10+CP11 full access */
    __asm volatile("dsb\n isb");
#endif
    uint32_t n_data = (uint32_t)((uintptr_t)__data_end - (uintptr_t)__data_start) / 4u;
    for (uint32_t i = 0; i < n_data; i++) {
        __data_start[i] = __data_load[i];
    }
    uint32_t n_bss = (uint32_t)((uintptr_t)__bss_end__ - (uintptr_t)__bss_start__) / 4u;
    for (uint32_t i = 0; i < n_bss; i++) {
        __bss_start__[i] = 0u;
    }
    paint_stack();
    tsp_exit(main());
}

__attribute__((section(".vectors"), used)) void (*const ts_vector_table[16])(void) = {
    (void (*)(void))(uintptr_t)__stack_top,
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
