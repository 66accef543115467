/* The executive's optional per-task instruction counter (exec.h icount hook, used by the PIL
 * image): off by default; when set, each task run is bracketed by two counter reads and the
 * difference is accumulated per task. A fake counter advanced by known amounts inside the tasks
 * (and between them, by the executive's own reads) gives the expected sums by hand. */
#include <string.h>
#include "topspin/exec.h"
#include "ts_test.h"

static uint32_t g_counter; /* fake instruction counter */
static uint32_t g_reads;

static uint32_t fake_icount(void)
{
    g_reads++;
    g_counter += 3u; /* the read itself "costs" 3: not charged to a task after the second read */
    return g_counter;
}

typedef struct {
    uint32_t cost; /* counter advance per run; doubled on odd runs for a distinct maximum */
    uint32_t runs;
} cost_t;

static ts_status_t costly_task(void *ctx, ts_exec_t *ex, ts_time_us_t t_us)
{
    cost_t *c = (cost_t *)ctx;
    (void)ex;
    (void)t_us;
    g_counter += (c->runs % 2u) ? 2u * c->cost : c->cost;
    c->runs++;
    return TS_OK;
}

static ts_exec_t g_ex;
#define FR INT64_C(100000)
static const ts_time_us_t T0 = INT64_C(1000000000);

static void test_default_off(void)
{
    cost_t a = {100, 0};
    CU_ASSERT_EQUAL_FATAL(ts_exec_init(&g_ex, FR, 1, 0), TS_OK);
    CU_ASSERT(g_ex.icount == NULL);
    ts_task_t t = {"a", 1, 0, costly_task, &a};
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &t), TS_OK);
    g_reads = 0;
    for (int k = 0; k < 5; k++)
        CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + k * FR), TS_OK);
    CU_ASSERT_EQUAL(a.runs, 5u);
    CU_ASSERT_EQUAL(g_reads, 0u);
    CU_ASSERT_EQUAL(g_ex.task_instr_sum[0], 0u);
    CU_ASSERT_EQUAL(g_ex.task_instr_max[0], 0u);
}

static void test_per_task_sums(void)
{
    /* task a every frame (cost 100, 200, 100, 200, ...), task b every 5th frame from frame 2
     * (cost 1000, 2000, ...). 10 frames: a runs 10 times (5 x 100 + 5 x 200 + 3 per read pair),
     * b runs at frames 2 and 7 (1000 + 2000, + 3 each). */
    cost_t a = {100, 0}, b = {1000, 0};
    CU_ASSERT_EQUAL_FATAL(ts_exec_init(&g_ex, FR, 1, 0), TS_OK);
    ts_task_t ta = {"a", 1, 0, costly_task, &a}, tb = {"b", 5, 2, costly_task, &b};
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &ta), TS_OK);
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &tb), TS_OK);
    g_ex.icount = fake_icount;
    g_reads = 0;
    for (int k = 0; k < 10; k++)
        CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0 + k * FR), TS_OK);
    CU_ASSERT_EQUAL(a.runs, 10u);
    CU_ASSERT_EQUAL(b.runs, 2u);
    CU_ASSERT_EQUAL(g_reads, 2u * 12u);
    CU_ASSERT_EQUAL(g_ex.task_instr_sum[0], 5u * 100u + 5u * 200u + 10u * 3u);
    CU_ASSERT_EQUAL(g_ex.task_instr_max[0], 203u);
    CU_ASSERT_EQUAL(g_ex.task_instr_sum[1], 1000u + 2000u + 2u * 3u);
    CU_ASSERT_EQUAL(g_ex.task_instr_max[1], 2003u);
    CU_ASSERT_EQUAL(g_ex.task_instr_sum[2], 0u);
    /* the run counters are the ordinary ones */
    CU_ASSERT_EQUAL(g_ex.task_stats[0].runs, 10u);
    CU_ASSERT_EQUAL(g_ex.task_stats[1].runs, 2u);
}

static void test_counter_wrap(void)
{
    /* a 32-bit counter that wraps between the two reads still gives the right difference */
    cost_t a = {500, 0};
    CU_ASSERT_EQUAL_FATAL(ts_exec_init(&g_ex, FR, 1, 0), TS_OK);
    ts_task_t ta = {"a", 1, 0, costly_task, &a};
    CU_ASSERT_EQUAL(ts_exec_add_task(&g_ex, &ta), TS_OK);
    g_ex.icount = fake_icount;
    g_counter = UINT32_MAX - 200u;
    CU_ASSERT_EQUAL(ts_exec_step(&g_ex, T0), TS_OK);
    CU_ASSERT_EQUAL(g_ex.task_instr_sum[0], 503u);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"icount hook off by default", test_default_off},
        {"per-task instruction sums and maxima", test_per_task_sums},
        {"counter wrap", test_counter_wrap},
    };
    return TS_RUN_SUITE("exec_icount", cases);
}
