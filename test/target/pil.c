/* Processor-in-the-loop flight image (tools/pil.py, make pil, docs/pil.md): one mission
 * application runs on the emulated Cortex-M7 (mps2-an500) behind the bus link's flight node,
 * speaking SLCAN over UART0 to the host simulator in lockstep, one application frame per STEP.
 *
 * The application is chosen at compile time (a flight image carries one mission; the budgets of
 * ARCHITECTURE.md s6 are per image): -DPIL_APP_INTERBALL, _SCD, _DEMO, _ROSAT, _USSP, default
 * busloop (mk/pil.mk builds build/cortex-m7/pil-<app>.elf; plain pil.elf is the busloop image).
 *
 * The link is chosen on the semihosting command line: "pil uart" (or none): SLCAN on CMSDK UART0;
 * "pil shlink RX TX": the same SLCAN byte stream through semihosting reads and writes of the host
 * FIFOs RX and TX (port_shlink.h; tools/pil.py bridges them to the simulator).
 *
 * The instruction count of every application frame (QEMU -icount, SysTick) goes back in the DONE
 * message; the executive's per-task counter hook (exec.h icount) accumulates every task's
 * instructions. At END the image prints its figures on the semihosting console and exits:
 *   pil.app=NAME, pil.frames, pil.frame_instr_mean / _max, pil.stack_bytes, error counters,
 *   pil.task=INDEX,NAME,DIVISOR,OFFSET,RUNS,MEAN,MAX (one line per task),
 *   pil.group=DIVISOR,FRAMES,MEAN,MAX (one line per rate group: the instructions of all its tasks
 * in a frame in which any of them ran). */
#include <string.h>
#include "topspin/bus.h"
#include "topspin/port.h"
#include "topspin/port_shlink.h"
#include "topspin/port_uart.h"

#if defined(PIL_APP_INTERBALL)
#include "topspin/app_interball.h"
typedef ts_interball_app_t pil_app_t;
#define PIL_APP_OPS ts_app_interball_ops
#elif defined(PIL_APP_SCD)
#include "topspin/app_scd.h"
typedef ts_scd_app_t pil_app_t;
#define PIL_APP_OPS ts_app_scd_ops
#elif defined(PIL_APP_DEMO)
#include "topspin/app_demo.h"
typedef ts_demo_app_t pil_app_t;
#define PIL_APP_OPS ts_app_demo_ops
#elif defined(PIL_APP_ROSAT)
#include "topspin/math.h"
#include "topspin/app_rosat.h"
typedef ts_rosat_app_t pil_app_t;
#define PIL_APP_OPS ts_app_rosat_ops
#elif defined(PIL_APP_USSP)
#include "topspin/app_ussp.h"
typedef ts_ussp_app_t pil_app_t;
#define PIL_APP_OPS ts_app_ussp_ops
#else
#include "topspin/app_busloop.h"
typedef ts_busloop_app_t pil_app_t;
#define PIL_APP_OPS ts_app_busloop_ops
#endif

extern const ts_app_ops_t PIL_APP_OPS;

static pil_app_t g_app; /* the application's state block, exactly its size */
static ts_bus_fsw_t g_fsw;
static tsp_uart_can_t g_uart;
static tsp_shlink_t g_link;

/* Rate groups (tasks of one divisor): instructions of the group in each frame it runs, from the
 * per-task sums of the executive's counter hook before and after the frame. */
#define PIL_MAX_GROUPS 8u
typedef struct {
    uint16_t divisor;
    uint32_t frames; /* frames in which a task of the group ran */
    uint64_t sum;
    uint32_t max;
} pil_group_t;

typedef struct {
    pil_group_t g[PIL_MAX_GROUPS];
    uint32_t n;
    uint64_t prev_sum[TS_EXEC_MAX_TASKS];
    uint32_t prev_runs[TS_EXEC_MAX_TASKS];
} pil_groups_t;

static pil_groups_t g_groups;

/* A console line without printf: text and unsigned decimals. */
typedef struct {
    char s[96];
    size_t n;
} line_t;

static void put_str(line_t *l, const char *s)
{
    while (*s && l->n + 1u < sizeof l->s)
        l->s[l->n++] = *s++;
    l->s[l->n] = '\0';
}

static void put_u32(line_t *l, uint32_t v)
{
    char d[10];
    size_t k = 0;
    do {
        d[k++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v && k < sizeof d);
    while (k && l->n + 1u < sizeof l->s)
        l->s[l->n++] = d[--k];
    l->s[l->n] = '\0';
}

static void account_groups(pil_groups_t *gs, const ts_exec_t *ex)
{
    uint32_t instr[PIL_MAX_GROUPS] = {0};
    bool ran[PIL_MAX_GROUPS] = {false};
    for (uint8_t i = 0; i < ex->n_tasks; i++) {
        const uint32_t d = (uint32_t)(ex->task_instr_sum[i] - gs->prev_sum[i]);
        const bool r = ex->task_stats[i].runs != gs->prev_runs[i];
        gs->prev_sum[i] = ex->task_instr_sum[i];
        gs->prev_runs[i] = ex->task_stats[i].runs;
        uint32_t k = 0;
        while (k < gs->n && gs->g[k].divisor != ex->tasks[i].divisor)
            k++;
        if (k == gs->n) {
            if (gs->n == PIL_MAX_GROUPS)
                continue; /* more divisors than groups kept: reported per task only */
            gs->g[gs->n++].divisor = ex->tasks[i].divisor;
        }
        instr[k] += d;
        ran[k] = ran[k] || r;
    }
    for (uint32_t k = 0; k < gs->n; k++) {
        if (!ran[k])
            continue;
        gs->g[k].frames++;
        gs->g[k].sum += instr[k];
        if (instr[k] > gs->g[k].max)
            gs->g[k].max = instr[k];
    }
}

static void report_groups(const pil_groups_t *gs)
{
    for (uint32_t k = 0; k < gs->n; k++) {
        const pil_group_t *g = &gs->g[k];
        line_t l = {{0}, 0};
        put_str(&l, "pil.group=");
        put_u32(&l, g->divisor);
        put_str(&l, ",");
        put_u32(&l, g->frames);
        put_str(&l, ",");
        put_u32(&l, g->frames ? (uint32_t)(g->sum / g->frames) : 0u);
        put_str(&l, ",");
        put_u32(&l, g->max);
        put_str(&l, "\n");
        tsp_puts(l.s);
    }
}

static void report_tasks(const ts_exec_t *ex)
{
    for (uint8_t i = 0; ex && i < ex->n_tasks; i++) {
        const ts_task_t *t = &ex->tasks[i];
        const uint32_t runs = ex->task_stats[i].runs;
        line_t l = {{0}, 0};
        put_str(&l, "pil.task=");
        put_u32(&l, i);
        put_str(&l, ",");
        put_str(&l, t->name ? t->name : "?");
        put_str(&l, ",");
        put_u32(&l, t->divisor);
        put_str(&l, ",");
        put_u32(&l, t->offset);
        put_str(&l, ",");
        put_u32(&l, runs);
        put_str(&l, ",");
        put_u32(&l, runs ? (uint32_t)(ex->task_instr_sum[i] / runs) : 0u);
        put_str(&l, ",");
        put_u32(&l, ex->task_instr_max[i]);
        put_str(&l, "\n");
        tsp_puts(l.s);
    }
}

/* Split the command line into at most max words in place; returns how many. */
static size_t words(char *s, const char **w, size_t max)
{
    size_t n = 0;
    while (*s && n < max) {
        while (*s == ' ')
            *s++ = '\0';
        if (!*s)
            break;
        w[n++] = s;
        while (*s && *s != ' ')
            s++;
    }
    return n;
}

int main(void)
{
    const ts_app_ops_t *app = &PIL_APP_OPS;
    if (app->mem_bytes != sizeof g_app) {
        tsp_puts("pil: application state size does not match its type\n");
        return 2;
    }
    char cmd[192];
    const char *w[4] = {"pil", "uart", "", ""};
    const size_t nw = tsp_cmdline(cmd, sizeof cmd) == TS_OK ? words(cmd, w, 4) : 0u;
    const bool shlink = nw >= 4u && strcmp(w[1], "shlink") == 0;
    ts_can_transport_t tp;
    if (shlink) {
        if (tsp_shlink_open(&g_link, w[2], w[3]) != TS_OK) {
            tsp_puts("pil: cannot open the host link files\n");
            return 4;
        }
        tp = tsp_shlink_transport(&g_link);
    } else {
        tsp_uart_init();
        tp = tsp_uart_can_transport(&g_uart);
    }
    tsp_icount_start();
    ts_bus_fsw_config_t c = {app, &g_app, tp, 1, tsp_icount_read, NULL, 0};
    if (ts_bus_fsw_init(&g_fsw, &c) != TS_OK)
        return 3;
    ts_exec_t *ex = NULL;
    while (!g_fsw.end) {
        ts_can_frame_t f;
        const ts_status_t st = c.tp.recv(c.tp.ctx, &f, -1);
        if (st == TS_ERR_STATE) {
            tsp_puts("pil: the host closed the link before END\n");
            return 5;
        }
        if (st != TS_OK)
            continue;
        const uint32_t steps = g_fsw.steps;
        (void)ts_bus_fsw_on_frame(&g_fsw, &c, &f);
        if (ex && g_fsw.steps != steps)
            account_groups(&g_groups, ex);
        /* the application is initialised by the node at its first TIME: hook the executive's
         * per-task counter then, before the first STEP */
        if (!ex && g_fsw.started) {
            ex = app->exec(&g_app);
            if (ex)
                ex->icount = tsp_icount_read;
        }
    }
    if (shlink)
        tsp_shlink_flush(&g_link); /* the acknowledgement of END is still in the buffer */
    line_t l = {{0}, 0};
    put_str(&l, "pil.app=");
    put_str(&l, app->name);
    put_str(&l, "\npil.link=");
    put_str(&l, shlink ? "shlink" : "uart");
    put_str(&l, "\n");
    tsp_puts(l.s);
    tsp_put_kv_u32("pil.frames", g_fsw.steps);
    tsp_put_kv_u32("pil.frame_instr_mean",
                   g_fsw.steps ? (uint32_t)(g_fsw.sum_instr / g_fsw.steps) : 0u);
    tsp_put_kv_u32("pil.frame_instr_max", g_fsw.max_instr);
    tsp_put_kv_u32("pil.step_errors", g_fsw.step_errors);
    tsp_put_kv_u32("pil.decode_errors", g_fsw.decode_errors);
    tsp_put_kv_u32("pil.missing_sensor_frames", g_fsw.missing_sensor_frames);
    tsp_put_kv_u32("pil.tc_accepted", g_fsw.tc_accepted);
    tsp_put_kv_u32("pil.tc_rejected", g_fsw.tc_rejected);
    tsp_put_kv_u32("pil.seq_errors", g_fsw.seq_errors);
    tsp_put_kv_u32("pil.slcan_errors", shlink ? g_link.rx.errors : g_uart.rx.errors);
    const ts_can_stats_t *ls = c.tp.stats;
    tsp_put_kv_u32("pil.link_rx_frames", ls->rx_frames);
    tsp_put_kv_u32("pil.link_tx_frames", ls->tx_frames);
    tsp_put_kv_u32("pil.link_reads", g_link.reads);
    tsp_put_kv_u32("pil.link_writes", g_link.writes);
    report_tasks(ex);
    report_groups(&g_groups);
    tsp_put_kv_u32("pil.stack_bytes", tsp_stack_used_bytes());
    return g_fsw.end_code;
}
