/* Instruction counts of the SCD flight modules on the QEMU targets (-icount): the whole SCD
 * application frame (10 Hz, spin-up active at 27 rpm with synthetic sun-sensor crossings and a
 * rotating field), and single calls of the coil switch, the magnetometer gyro and the pulse
 * estimator. Sensors are synthesised outside the measured intervals. */
#include <stdint.h>
#include "topspin/app_scd.h"
#include "topspin/math.h"
#include "topspin/port.h"

#define N_FRAMES 6000u /* 10 minutes */
static ts_scd_app_t g_app;

typedef struct {
    uint64_t sum;
    uint32_t max, n;
} stat_t;

static void add(stat_t *s, uint32_t v)
{
    s->sum += v;
    s->n++;
    if (v > s->max)
        s->max = v;
}

static void put(const char *mean_key, const char *max_key, const stat_t *s)
{
    tsp_put_kv_u32(mean_key, s->n ? (uint32_t)(s->sum / s->n) : 0u);
    tsp_put_kv_u32(max_key, s->max);
}

int main(void)
{
    const ts_time_us_t t0 = INT64_C(820497600000000);
    if (ts_scd_app_init(&g_app, t0, NULL, 0) != TS_OK)
        return 2;
    const double w = 27.0 * TS_TWO_PI / 60.0, dt = 0.1;
    ts_sincos_gen_t rot;
    ts_sincos_gen_init(&rot, 0.0, w * dt);
    double rev = 0.0, next_cross = 1.0;
    stat_t frame = {0, 0, 0}, sw = {0, 0, 0}, gyro = {0, 0, 0}, pulse = {0, 0, 0};
    tsp_icount_start();
    for (uint32_t k = 0; k < N_FRAMES; k++) {
        ts_time_us_t t = t0 + (ts_time_us_t)k * g_app.exec.frame_us;
        ts_sensors_t *s = &g_app.sensors;
        rev += w * dt / TS_TWO_PI;
        s->dss.valid = true;
        s->dss.crossing = rev >= next_cross;
        if (s->dss.crossing) {
            s->dss.t_crossing_us = t - (ts_time_us_t)((rev - next_cross) / (w / TS_TWO_PI) * 1e6);
            s->dss.toggle_bit = (uint8_t)(((uint32_t)next_cross / 16u) & 1u);
            s->dss.aspect_code = 80;
            next_cross += 1.0;
        }
        s->mag.valid = true;
        s->mag.t_us = t;
        ts_v3_set(s->mag.b_body_nT, 30000.0 * rot.c, -30000.0 * rot.s, 20000.0);
        ts_sincos_gen_next(&rot);
        uint32_t i0 = tsp_icount_read();
        (void)ts_scd_app_step(&g_app, t);
        add(&frame, tsp_icount_read() - i0);
        /* single module calls on copies (state of the running application untouched) */
        ts_spincoil_switch_state_t ss = g_app.sw;
        ts_spincoil_switch_output_t so;
        ts_spincoil_switch_input_t si = {true, {0}, true, 1, true, w};
        ts_v3_copy(si.b_body_nT, s->mag.b_body_nT);
        i0 = tsp_icount_read();
        (void)ts_spincoil_switch_step(&ss, &g_app.sw_cfg, 0, &si, &so);
        add(&sw, tsp_icount_read() - i0);
        ts_spincoil_maggyro_state_t gs = g_app.gyro;
        ts_spincoil_maggyro_output_t go;
        ts_spincoil_maggyro_input_t gi = {true, t + 1, {0}, true, w};
        ts_v3_copy(gi.b_body_nT, s->mag.b_body_nT);
        i0 = tsp_icount_read();
        (void)ts_spincoil_maggyro_step(&gs, &g_app.gyro_cfg, t + 1, &gi, &go);
        add(&gyro, tsp_icount_read() - i0);
        if (s->dss.crossing) {
            ts_spincoil_pulse_state_t ps = g_app.dss;
            ts_spincoil_pulse_output_t po;
            ts_spincoil_pulse_input_t pi = {true, s->dss.t_crossing_us + 1};
            i0 = tsp_icount_read();
            (void)ts_spincoil_pulse_step(&ps, &g_app.dss_cfg, t + 1, &pi, &po);
            add(&pulse, tsp_icount_read() - i0);
        }
    }
    tsp_put_kv_u32("frames", N_FRAMES);
    put("scd_frame_instr_mean", "scd_frame_instr_max", &frame);
    put("switch_instr_mean", "switch_instr_max", &sw);
    put("maggyro_instr_mean", "maggyro_instr_max", &gyro);
    put("pulse_instr_mean", "pulse_instr_max", &pulse);
    tsp_put_kv_u32("activations", g_app.sw.activations);
    tsp_put_kv_u32("stack_bytes", tsp_stack_used_bytes());
    tsp_put_kv_u32("app_state_bytes", (uint32_t)sizeof g_app);
    return g_app.sw.activations > 0 ? 0 : 4;
}
