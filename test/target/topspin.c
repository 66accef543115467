/* Flight image main for the QEMU targets: runs the flight application for a fixed number of
 * frames, measuring instructions per minor frame (QEMU -icount), and prints the telemetry
 * checksum that tools/target_check.py compares with the host build. */
#include <stdint.h>
#include "topspin/app_demo.h"
#include "topspin/port.h"

#define N_FRAMES 3000u
static ts_demo_app_t g_app;

int main(void)
{
    uint64_t instr_sum = 0;
    uint32_t instr_max = 0;
    const ts_time_us_t t0 = INT64_C(820497600000000); /* 2026-01-01T12:00:00 TT */
    if (ts_demo_app_init(&g_app, t0) != TS_OK)
        return 2;
    tsp_icount_start();
    for (uint32_t k = 0; k < N_FRAMES; k++) {
        uint32_t i0 = tsp_icount_read();
        (void)ts_demo_app_step(&g_app, t0 + (ts_time_us_t)k * g_app.exec.frame_us);
        uint32_t di = tsp_icount_read() - i0;
        instr_sum += di;
        if (di > instr_max)
            instr_max = di;
    }
    tsp_put_kv_u32("frames", N_FRAMES);
    tsp_put_kv_u32("tm_packets", g_app.tm_packets);
    tsp_put_kv_u32("tm_bad", g_app.tm_bad);
    tsp_put_kv_hex("tm_crc32", g_app.tm_crc32);
    tsp_put_kv_u32("frame_instr_mean", (uint32_t)(instr_sum / N_FRAMES));
    tsp_put_kv_u32("frame_instr_max", instr_max);
    tsp_put_kv_u32("stack_bytes", tsp_stack_used_bytes());
    return g_app.tm_bad == 0 ? 0 : 4;
}
