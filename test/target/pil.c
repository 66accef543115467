/* Processor-in-the-loop flight image (tools/pil.py, make pil): the flight application runs on the
 * emulated Cortex-M7 (mps2-an500) behind the bus link's flight node, speaking SLCAN over UART0 to
 * the host's lockstep simulator, one application frame per STEP. The instruction count of every
 * application frame (QEMU -icount) goes back in the DONE message; at END the image prints its
 * figures on the semihosting console (frames, mean/max instructions, per-slot means, stack) and
 * exits. The application is the first semihosting command-line argument (default busloop). */
#include <string.h>
#include "topspin/bus.h"
#include "topspin/port.h"
#include "topspin/port_uart.h"

#define SLOTS 10u /* frame index mod 10: the 10 Hz frame positions of the 1 Hz group */
/* application state: the largest application of the registry fits (ARCHITECTURE.md s6 budget:
 * .data + .bss <= 24 KiB for the whole image) */
#define PIL_APP_MEM_BYTES 18432u
static unsigned char g_mem[PIL_APP_MEM_BYTES] __attribute__((aligned(8)));
static ts_bus_fsw_t g_fsw;
static tsp_uart_can_t g_uart;
static char g_cmdline[80];

/* SYS_GET_CMDLINE (0x15): "image arg ..." from -semihosting-config ...,arg=... */
static const char *app_name(void)
{
    static volatile uint32_t blk[2];
    blk[0] = (uint32_t)(uintptr_t)g_cmdline;
    blk[1] = sizeof g_cmdline - 1u;
    register uint32_t r0 __asm("r0") = 0x15u;
    register volatile uint32_t *r1 __asm("r1") = blk;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    if (r0 != 0u)
        return "busloop";
    const char *sp = strchr(g_cmdline, ' ');
    return sp && sp[1] ? sp + 1 : "busloop";
}

/* The applications this PIL image carries. A flight image carries one mission (the budgets of
 * ARCHITECTURE.md s6 are per image); linking the whole registry (all five missions) would give
 * 107 KB of .text on the M7, over the 96 KiB budget. */
extern const ts_app_ops_t ts_app_busloop_ops, ts_app_demo_ops;
static const ts_app_ops_t *const k_pil_apps[] = {&ts_app_busloop_ops, &ts_app_demo_ops};

static const ts_app_ops_t *find_app(const char *name)
{
    for (size_t i = 0; i < sizeof k_pil_apps / sizeof k_pil_apps[0]; i++)
        if (strcmp(k_pil_apps[i]->name, name) == 0)
            return k_pil_apps[i];
    return NULL;
}

int main(void)
{
    const ts_app_ops_t *app = find_app(app_name());
    if (!app || app->mem_bytes > sizeof g_mem) {
        tsp_puts("pil: unknown application, or its state is larger than PIL_APP_MEM_BYTES\n");
        return 2;
    }
    tsp_uart_init();
    tsp_icount_start(); /* also keeps a QEMU timer running: avoids the 1 s UART RX stall */
    ts_bus_fsw_config_t c = {app,  g_mem, tsp_uart_can_transport(&g_uart), 1, tsp_icount_read,
                             NULL, 0};
    if (ts_bus_fsw_init(&g_fsw, &c) != TS_OK)
        return 3;
    uint64_t slot_sum[SLOTS] = {0};
    uint32_t slot_n[SLOTS] = {0};
    while (!g_fsw.end) {
        ts_can_frame_t f;
        uint32_t steps = g_fsw.steps;
        if (c.tp.recv(c.tp.ctx, &f, -1) != TS_OK)
            continue;
        (void)ts_bus_fsw_on_frame(&g_fsw, &c, &f);
        if (g_fsw.steps != steps) {
            slot_sum[steps % SLOTS] += g_fsw.last_instr;
            slot_n[steps % SLOTS]++;
        }
    }
    tsp_put_kv_u32("pil.frames", g_fsw.steps);
    tsp_put_kv_u32("pil.frame_instr_mean",
                   g_fsw.steps ? (uint32_t)(g_fsw.sum_instr / g_fsw.steps) : 0u);
    tsp_put_kv_u32("pil.frame_instr_max", g_fsw.max_instr);
    static const char *const KEYS[SLOTS] = {"pil.slot0_instr_mean", "pil.slot1_instr_mean",
                                            "pil.slot2_instr_mean", "pil.slot3_instr_mean",
                                            "pil.slot4_instr_mean", "pil.slot5_instr_mean",
                                            "pil.slot6_instr_mean", "pil.slot7_instr_mean",
                                            "pil.slot8_instr_mean", "pil.slot9_instr_mean"};
    for (unsigned i = 0; i < SLOTS; i++)
        tsp_put_kv_u32(KEYS[i], slot_n[i] ? (uint32_t)(slot_sum[i] / slot_n[i]) : 0u);
    tsp_put_kv_u32("pil.decode_errors", g_fsw.decode_errors);
    tsp_put_kv_u32("pil.missing_sensor_frames", g_fsw.missing_sensor_frames);
    tsp_put_kv_u32("pil.tc_accepted", g_fsw.tc_accepted);
    tsp_put_kv_u32("pil.slcan_errors", g_uart.rx.errors);
    tsp_put_kv_u32("pil.stack_bytes", tsp_stack_used_bytes());
    return g_fsw.end_code;
}
