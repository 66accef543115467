/* Flight image main for the QEMU targets: the demo mission (one mission per flight image: the
 * budgets of ARCHITECTURE.md s6 are per image) in one statically allocated state block. It runs
 * for a fixed number of frames, measures instructions per minor frame (QEMU -icount) and prints
 * the telemetry checksum that tools/target_check.py compares with the host build. */
#include <stdint.h>
#include "topspin/app.h"
#include "topspin/app_demo.h"
#include "topspin/port.h"

#define N_FRAMES 3000u
#define APP_MEM_BYTES (16u * 1024u) /* checked below */
extern const ts_app_ops_t ts_app_demo_ops;
static uint64_t g_mem[APP_MEM_BYTES / sizeof(uint64_t)];

int main(void)
{
    const ts_app_ops_t *app = &ts_app_demo_ops;
    if (app->mem_bytes > sizeof g_mem) {
        tsp_puts("demo: application state larger than the image's block\n");
        return 5;
    }
    /* 2026-01-01T00:00:00 TT = 9496.5 days after J2000.0 */
    const ts_time_us_t t0 = INT64_C(820497600000000);
    if (app->init(g_mem, t0, NULL, 0) != TS_OK)
        return 2;
    ts_exec_t *ex = app->exec(g_mem);
    static ts_tm_sink_t sink; /* this platform's downlink: the application never drains */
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
        ts_tm_drain(&ex->tm, &sink);
    }
    tsp_put_kv_u32("frames", N_FRAMES);
    tsp_put_kv_u32("tm_packets", sink.packets);
    tsp_put_kv_u32("tm_bad", sink.bad);
    tsp_put_kv_u32("tm_seq_gaps", sink.seq_gaps);
    tsp_put_kv_hex("tm_crc32", sink.crc32);
    tsp_put_kv_u32("frame_instr_mean", (uint32_t)(instr_sum / N_FRAMES));
    tsp_put_kv_u32("frame_instr_max", instr_max);
    tsp_put_kv_u32("stack_bytes", tsp_stack_used_bytes());
    return sink.bad == 0 && sink.seq_gaps == 0 ? 0 : 4;
}
