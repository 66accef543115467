/* Semihosting console/exit and SysTick instruction counting for QEMU Cortex-M runs. */
#include <stdint.h>
#include "topspin/port.h"

static uint32_t semihost(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm("r0") = op;
    register const void *r1 __asm("r1") = arg;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void tsp_puts(const char *s)
{
    (void)semihost(0x04u, s); /* SYS_WRITE0 */
}

static void put_kv(const char *key, uint32_t v, int hex)
{
    char buf[48];
    uint32_t n = 0;
    while (*key && n < 32u) {
        buf[n++] = *key++;
    }
    buf[n++] = '=';
    char digits[12];
    uint32_t nd = 0, base = hex ? 16u : 10u;
    do {
        uint32_t d = v % base;
        digits[nd++] = "0123456789abcdef"[d]; /* d < base <= 16 */
        v /= base;
    } while (v && nd < sizeof digits);
    if (hex != 0) {
        while (nd < 8u) {
            digits[nd++] = '0';
        }
    }
    while (nd != 0u) {
        buf[n++] = digits[--nd];
    }
    buf[n++] = '\n';
    buf[n] = '\0';
    tsp_puts(buf);
}

void tsp_put_kv_u32(const char *key, uint32_t v)
{
    put_kv(key, v, 0);
}

void tsp_put_kv_hex(const char *key, uint32_t v)
{
    put_kv(key, v, 1);
}

void tsp_exit(int status)
{
    /* SYS_EXIT with ADP_Stopped_ApplicationExit (0x20026) and the code (SYS_EXIT_EXTENDED form) */
    static volatile uint32_t blk[2];
    blk[0] = 0x20026u;
    blk[1] = (uint32_t)status;
    (void)semihost(0x20u, (const void *)blk);
    for (;;) {
    }
}

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
/* SysTick is a 24-bit down counter (a wrap every 2^24 ticks = 671 M instructions); the reads
 * extend it in software to a 32-bit tick count, so that the difference of two reads is right even
 * when the counter wrapped in between (it used to come out near 2^32 then). */
static uint32_t icount_last_cvr, icount_ticks;

void tsp_icount_start(void)
{
    SYST_RVR = 0x00FFFFFFu;
    SYST_CVR = 0u;
    SYST_CSR = 5u; /* enable, processor clock, no interrupt */
    icount_last_cvr = SYST_CVR;
    icount_ticks = 0u;
}

uint32_t tsp_icount_read(void)
{
    /* SysTick counts down; 25 MHz timer vs 1 ns per instruction at -icount shift=0. The product
     * wraps modulo 2^32 like the tick count, so differences of reads stay exact. */
    const uint32_t now = SYST_CVR;
    icount_ticks += (icount_last_cvr - now) & 0x00FFFFFFu;
    icount_last_cvr = now;
    return icount_ticks * 40u;
}
