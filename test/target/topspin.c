/* Flight image main for the QEMU targets. It links every registered flight application (so that
 * `make size` measures the whole flight code) into one statically allocated state block, runs the
 * demo application for a fixed number of frames, measures instructions per minor frame (QEMU
 * -icount) and prints the telemetry checksum that tools/target_check.py compares with the host. */
#include <stdint.h>
#include "topspin/app.h"
#include "topspin/app_demo.h"
#include "topspin/port.h"

#define N_FRAMES 3000u
#define APP_MEM_BYTES (20u * 1024u) /* one application at a time; checked below */
static uint64_t g_mem[APP_MEM_BYTES / sizeof(uint64_t)];

int main(void)
{
    for (uint32_t i = 0; ts_app_registry[i]; i++)
        if (ts_app_registry[i]->mem_bytes > sizeof g_mem) {
            tsp_puts(ts_app_registry[i]->name);
            tsp_puts(": application state larger than the image's block\n");
            return 5;
        }
    const ts_app_ops_t *app = ts_app_find("demo");
    if (!app)
        return 2;
    const ts_time_us_t t0 = INT64_C(820497600000000); /* 2026-01-01T12:00:00 TT */
    if (app->init(g_mem, t0, NULL, 0) != TS_OK)
        return 2;
    const ts_exec_t *ex = app->exec(g_mem);
    uint64_t instr_sum = 0;
    uint32_t instr_max = 0;
    tsp_icount_start();
    for (uint32_t k = 0; k < N_FRAMES; k++) {
        uint32_t i0 = tsp_icount_read();
        (void)app->step(g_mem, t0 + (ts_time_us_t)k * ex->frame_us);
        uint32_t di = tsp_icount_read() - i0;
        instr_sum += di;
        if (di > instr_max)
            instr_max = di;
    }
    const ts_demo_app_t *demo = (const ts_demo_app_t *)(const void *)g_mem;
    tsp_put_kv_u32("frames", N_FRAMES);
    tsp_put_kv_u32("tm_packets", demo->tm_packets);
    tsp_put_kv_u32("tm_bad", demo->tm_bad);
    tsp_put_kv_hex("tm_crc32", demo->tm_crc32);
    tsp_put_kv_u32("frame_instr_mean", (uint32_t)(instr_sum / N_FRAMES));
    tsp_put_kv_u32("frame_instr_max", instr_max);
    tsp_put_kv_u32("stack_bytes", tsp_stack_used_bytes());
    return demo->tm_bad == 0 ? 0 : 4;
}
