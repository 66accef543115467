/* ROSAT application on the flight processor: instructions per 10 Hz minor frame (QEMU -icount).
 * A small synthetic environment drives the data pool (inertial hold, circular 580 km orbit,
 * axial dipole field, fixed sun, x and s gyros with drift, four wheels): 20 minutes of frames
 * starting 10 minutes before eclipse entry, so sunlit frames (sun updates, sun rate, unloading)
 * and eclipse frames (magnetometer every 10 s) are both counted. The sensed field is the
 * onboard model itself (a consistent synthetic world; accuracy is measured on the host). Only the
 * app step is counted; the environment is computed outside the measured interval. */
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "topspin/ephem.h"
#include "topspin/igrf.h"
#include "topspin/math.h"
#include "topspin/port.h"
#include "topspin/app_rosat.h"

#define N_FRAMES 12000u
static ts_rosat_app_t g_app;
static ts_tm_sink_t g_sink; /* this platform's downlink: the application never drains */

static void environment(ts_sensors_t *se, ts_time_us_t t_us, double t_s, const double q_true[4])
{
    const double a_km = 6958.137, n = sqrt(398600.4418 / (a_km * a_km * a_km));
    const double inc = 53.0 * TS_DEG2RAD, u = TS_PI / 2.0 + n * t_s; /* eclipse from ~u = 114 deg */
    double r[3] = {a_km * cos(u), a_km * sin(u) * cos(inc), a_km * sin(u) * sin(inc)};
    double s_eci[3];
    ts_sun_eci(t_us, s_eci, NULL);
    double b[3];
    (void)ts_igrf_eci(&ts_igrf14_model, t_us, 8, r, b);
    memset(se, 0, sizeof *se);
    /* only the position: the app evaluates its own IGRF (degree 8, 1 Hz) and solar ephemeris,
     * so their cost is in the count */
    se->ref.pos_valid = true;
    ts_v3_copy(se->ref.r_eci_km, r);
    double along = ts_v3_dot(r, s_eci), perp[3];
    ts_v3_axpy(perp, -along, s_eci, r);
    bool shadow = along < 0.0 && ts_v3_norm(perp) < 6378.137;
    se->sun2.valid = !shadow;
    ts_quat_rotate_frame(se->sun2.s_body, q_true, s_eci);
    se->mag.valid = true;
    ts_quat_rotate_frame(se->mag.b_body_nT, q_true, b);
    se->gyro.n = 2;
    se->gyro.valid[0] = se->gyro.valid[1] = true;
    se->gyro.rate_radps[0] = 7.0 / 3600.0 * TS_DEG2RAD;
    se->gyro.rate_radps[1] = -4.0 / 3600.0 * TS_DEG2RAD;
    se->wheels.valid = true;
    se->wheels.n = 4;
    for (int j = 0; j < 4; j++)
        se->wheels.speed_radps[j] = 10.0 * (j + 1);
}

int main(void)
{
    const ts_time_us_t t0 = INT64_C(827290000000000); /* 2026-03-20 */
    /* -x at the sun, z towards the celestial north (TRIAD) */
    double q_true[4], s0[3];
    ts_sun_eci(t0, s0, NULL);
    const double mx[3] = {-1, 0, 0}, z[3] = {0, 0, 1};
    ts_m3_t A;
    if (ts_triad(&A, mx, z, s0, z) != TS_OK)
        return 3;
    ts_dcm_to_quat(q_true, &A);
    ts_app_param_t params[] = {{"rosat.mode", 1.0}, {"rosat.unload_inhibit_shadow", 1.0}};
    if (ts_rosat_app_init(&g_app, t0, params, 2) != TS_OK)
        return 2;
    uint64_t instr_sum = 0;
    uint32_t instr_max = 0;
    tsp_icount_start();
    for (uint32_t k = 0; k < N_FRAMES; k++) {
        ts_time_us_t t = t0 + (ts_time_us_t)k * 100000;
        environment(&g_app.sensors, t, (double)k * 0.1, q_true);
        uint32_t i0 = tsp_icount_read();
        (void)ts_rosat_app_step(&g_app, t);
        uint32_t di = tsp_icount_read() - i0;
        instr_sum += di;
        if (di > instr_max)
            instr_max = di;
        ts_tm_drain(&g_app.exec.tm, &g_sink);
    }
    double err = ts_quat_angle_between(g_app.att.q_body_eci, q_true) * TS_RAD2DEG;
    tsp_put_kv_u32("frames", N_FRAMES);
    tsp_put_kv_u32("frame_instr_mean", (uint32_t)(instr_sum / N_FRAMES));
    tsp_put_kv_u32("frame_instr_max", instr_max);
    tsp_put_kv_u32("stack_bytes", tsp_stack_used_bytes());
    tsp_put_kv_u32("app_bytes", (uint32_t)sizeof g_app);
    tsp_put_kv_u32("tm_packets", g_sink.packets);
    tsp_put_kv_u32("status_errors", g_app.status_errors);
    tsp_put_kv_u32("att_err_mdeg", (uint32_t)(err * 1000.0));
    return g_app.status_errors == 0 ? 0 : 4;
}
