/* Instruction counter across a SysTick wrap (tsp_icount_read, test/py/test_icount_wrap.py): the
 * same fixed loop is counted once well away from a wrap of the 24-bit SysTick and once straddling
 * one; both counts must agree. Before the counter was extended in software, the straddling count
 * came out near 2^32. */
#include <stdint.h>
#include "topspin/port.h"

#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

static uint32_t timed_loop(void)
{
    const uint32_t i0 = tsp_icount_read();
    for (volatile uint32_t k = 0; k < 20000u; k = k + 1u) {
    }
    return tsp_icount_read() - i0;
}

int main(void)
{
    tsp_icount_start();
    const uint32_t away = timed_loop();
    /* SysTick counts down from 0xFFFFFF: burn instructions without touching the counter (slow
     * under -icount) until the loop below (~200,000 instructions = ~5,000 ticks) must cross the
     * wrap, halving the distance each round and reading the counter as a platform loop does
     * (consecutive reads well below 2^24 ticks apart) */
    for (uint32_t cvr = SYST_CVR; cvr > 2000u || cvr < 100u; cvr = SYST_CVR) {
        const uint32_t ticks = cvr > 2000u ? (cvr - 1000u) / 2u : cvr + 16000000u;
        for (volatile uint32_t k = 0; k < ticks; k = k + 1u) { /* a few instructions: < 1 tick */
        }
        (void)tsp_icount_read();
    }
    const uint32_t before = SYST_CVR;
    const uint32_t across = timed_loop();
    const uint32_t after = SYST_CVR;
    tsp_put_kv_u32("icount.away", away);
    tsp_put_kv_u32("icount.across", across);
    tsp_put_kv_u32("icount.wrapped", after > before ? 1u : 0u);
    return 0;
}
