/* topspin-demo: run the demo flight application on the host and print a telemetry summary.
 * Usage: topspin-demo [--frames N]   (default 3000, the same run as the target image) */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "topspin/app_demo.h"

static ts_demo_app_t g_app;

int main(int argc, char **argv)
{
    unsigned long frames = 3000;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
            char *end;
            frames = strtoul(argv[++i], &end, 10);
            if (*end || frames == 0 || frames > 100000000ul) {
                fprintf(stderr, "topspin-demo: --frames needs a whole number 1..1e8\n");
                return 2;
            }
        } else {
            fprintf(stderr, "usage: topspin-demo [--frames N]\n");
            return 2;
        }
    }
    /* 2026-01-01T00:00:00 TT = 9496.5 days after J2000.0 */
    const ts_time_us_t t0 = INT64_C(820497600000000);
    if (ts_demo_app_init(&g_app, t0) != TS_OK)
        return 1;
    ts_tm_sink_t sink = {0}; /* this platform's downlink: the application never drains */
    for (unsigned long k = 0; k < frames; k++) {
        (void)ts_demo_app_step(&g_app, t0 + (ts_time_us_t)k * g_app.exec.frame_us);
        ts_tm_drain(&g_app.exec.tm, &sink);
    }
    const ts_exec_t *ex = &g_app.exec;
    printf("frames=%lu\n", frames);
    printf("tm_packets=%" PRIu32 "\n", sink.packets);
    printf("tm_bad=%" PRIu32 "\n", sink.bad);
    printf("tm_seq_gaps=%" PRIu32 "\n", sink.seq_gaps);
    printf("tm_crc32=%08" PRIx32 "\n", sink.crc32);
    printf("mode=%u mode_transitions=%" PRIu32 "\n", ex->mode, ex->mode_transitions);
    printf("ttq_executed=%" PRIu32 " tc_accepted=%" PRIu32 " tc_rejected=%" PRIu32 "\n",
           ex->ttq.executed, ex->tc_accepted, ex->tc_rejected);
    for (unsigned i = 0; i < ex->n_tasks; i++)
        printf("task %-8s divisor=%u runs=%" PRIu32 " errors=%" PRIu32 "\n", ex->tasks[i].name,
               ex->tasks[i].divisor, ex->task_stats[i].runs, ex->task_stats[i].errors);
    printf("spin_phase_deg=%.6f\n", g_app.demo.phase_rad * 57.29577951308232);
    return sink.bad == 0 && sink.seq_gaps == 0 ? 0 : 1;
}
